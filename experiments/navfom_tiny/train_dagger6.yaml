# Training navfom-tiny, stage 1g (after collect_dagger6.yaml): stage 1f's model (train_dagger5.yaml) trained on,
# front camera only with a short history, on the demonstrations, all six DAgger rounds and rounds 5 and 6's
# counterfactual copies (the same frames under other objects' instructions).
#   navlab collect experiments/navfom_tiny/collect_dagger6.yaml
#   navlab train experiments/navfom_tiny/train_dagger6.yaml
name: navfom_tiny_dagger6
data:
  - data/navfom_tiny
  - data/navfom_tiny_dagger
  - data/navfom_tiny_dagger2
  - data/navfom_tiny_dagger3
  - data/navfom_tiny_dagger4
  - data/navfom_tiny_dagger5
  - data/navfom_tiny_dagger6
out: runs/train/navfom_tiny_dagger6
model:
  checkpoint: runs/train/navfom_tiny_dagger5/model
seed: 9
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
