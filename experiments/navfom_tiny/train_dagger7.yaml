# Training navfom-tiny, stage 1h (after collect_dagger7.yaml): stage 1g's model (train_dagger6.yaml) trained on,
# front camera only with a short history, on the demonstrations, all seven DAgger rounds and rounds 5-7's
# counterfactual copies (the same frames under other objects' instructions).
# Not run yet: the next round after the shipped stage 1g (its measured figures are 1g's, in the README).
#   navlab collect experiments/navfom_tiny/collect_dagger7.yaml
#   navlab train experiments/navfom_tiny/train_dagger7.yaml
name: navfom_tiny_dagger7
data:
  - data/navfom_tiny
  - data/navfom_tiny_dagger
  - data/navfom_tiny_dagger2
  - data/navfom_tiny_dagger3
  - data/navfom_tiny_dagger4
  - data/navfom_tiny_dagger5
  - data/navfom_tiny_dagger6
  - data/navfom_tiny_dagger7
out: runs/train/navfom_tiny_dagger7
model:
  checkpoint: runs/train/navfom_tiny_dagger6/model
seed: 10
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
