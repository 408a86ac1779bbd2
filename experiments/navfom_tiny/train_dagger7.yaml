# Training navfom-tiny, stage 1h (after collect_dagger7.yaml): stage 1g's model (train_dagger6.yaml)
# fine-tuned on DAgger round 7 alone (object goal with counterfactual copies, and point goal again), front
# camera only with a short history, at stage 1e's gentler rate: one round is what a fresh machine can collect
# in minutes, and 1e showed a one-round fine-tune keeps the object-goal skill (27 % against 28 %).
# Validation: 36 % wheeled object goal (1g 37 %), point goal 0 % wheeled and 5 % quadruped (1g the same): the
# object goal kept, the point goal not recovered, so 1h is not shipped.
#   navlab collect experiments/navfom_tiny/collect_dagger7.yaml
#   navlab train experiments/navfom_tiny/train_dagger7.yaml
name: navfom_tiny_dagger7
data: [data/navfom_tiny_dagger7]
out: runs/train/navfom_tiny_dagger7
model:
  checkpoint: runs/train/navfom_tiny_dagger6/model
seed: 10
steps: 800
batch_size: 64
micro_batches: 4
qa_fraction: 0.125
lr: 0.0003
min_lr_ratio: 0.1
warmup_steps: 20
weight_decay: 0.01
grad_clip: 1.0
budget: 160
max_cameras: 1
feature_cache: auto
val_fraction: 0.03
log_every: 10
val_every: 200
ckpt_every: 200
threads: 2
