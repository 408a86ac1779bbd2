# Training navfom-tiny with the pretrained lab towers, stage 1b (after collect_towers_dagger.yaml): stage 1's
# model (train_towers.yaml) trained on, front camera only with a short history, on the demonstrations plus the
# DAgger round (the states stage 1 drove into, with the expert's labels and counterfactual instructions).
#   navlab collect experiments/navfom_tiny/collect_towers_dagger.yaml
#   navlab train experiments/navfom_tiny/train_towers_dagger.yaml
name: navfom_tiny_towers_dagger
data: [data/navfom_tiny, data/navfom_tiny_towers_dagger]
out: runs/train/navfom_tiny_towers_dagger
model:
  checkpoint: runs/train/navfom_tiny_towers/model
seed: 2
steps: 1500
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
