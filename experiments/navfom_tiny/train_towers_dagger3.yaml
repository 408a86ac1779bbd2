# Training navfom-tiny with the pretrained lab towers, stage 1d (after collect_towers_dagger3.yaml): stage 1c's
# model trained on, front camera only, on the demonstrations plus the three lab-tower DAgger rounds.
#   navlab collect experiments/navfom_tiny/collect_towers_dagger3.yaml
#   navlab train experiments/navfom_tiny/train_towers_dagger3.yaml
name: navfom_tiny_towers_dagger3
data: [data/navfom_tiny, data/navfom_tiny_towers_dagger, data/navfom_tiny_towers_dagger2, data/navfom_tiny_towers_dagger3]
out: runs/train/navfom_tiny_towers_dagger3
model:
  checkpoint: navfom-tiny-towers
seed: 4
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
