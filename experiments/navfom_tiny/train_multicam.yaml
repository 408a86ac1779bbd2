# Training navfom-tiny, optional stage 2: from the shipped stage-1g model (train_dagger6.yaml), on the
# demonstrations plus the DAgger rounds, 1-4 cameras per episode (the front one and a random subset of the
# others) with a longer history (budget 400). Not part of the shipped checkpoint's recipe: navfom-tiny is
# train_dagger6.yaml's model (README, "Data, training and the shipped checkpoint").
#   navlab train experiments/navfom_tiny/train_multicam.yaml
name: navfom_tiny_multicam
data: [data/navfom_tiny, data/navfom_tiny_dagger, data/navfom_tiny_dagger2, data/navfom_tiny_dagger3, data/navfom_tiny_dagger4,
  data/navfom_tiny_dagger5, data/navfom_tiny_dagger6]
out: runs/train/navfom_tiny_multicam
model:
  checkpoint: runs/train/navfom_tiny_dagger6/model
seed: 1
steps: 800
batch_size: 32
micro_batches: 4
qa_fraction: 0.125
lr: 0.0005
min_lr_ratio: 0.1
warmup_steps: 20
weight_decay: 0.01
grad_clip: 1.0
budget: 400
max_cameras: 4
feature_cache: auto
val_fraction: 0.03
log_every: 10
val_every: 200
ckpt_every: 200
threads: 2
