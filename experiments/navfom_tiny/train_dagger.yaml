# Training navfom-tiny, stage 1b (after collect_dagger.yaml): stage 1's model (train.yaml) trained on, still
# front camera only with a short history, on the demonstrations plus the DAgger round, whose steps are the
# states stage 1 itself drove into (next to the wrong object, facing a wall) with the expert's labels.
#   navlab collect experiments/navfom_tiny/collect_dagger.yaml
#   navlab train experiments/navfom_tiny/train_dagger.yaml
#   navlab train experiments/navfom_tiny/train_multicam.yaml       (stage 2, from this run's model)
name: navfom_tiny_dagger
data: [data/navfom_tiny, data/navfom_tiny_dagger]
out: runs/train/navfom_tiny_dagger
model:
  checkpoint: runs/train/navfom_tiny/model
seed: 2
steps: 1200
batch_size: 64
micro_batches: 4
qa_fraction: 0.125
lr: 0.0005
min_lr_ratio: 0.1
warmup_steps: 20
weight_decay: 0.01
grad_clip: 1.0
budget: 160
max_cameras: 1
feature_cache: auto
val_fraction: 0.03
log_every: 10
val_every: 300
ckpt_every: 300
threads: 2
