# The multi-body NavFoM, stage 7: stage 6 (train_stage6.yaml) continued for 400 steps with the car-only DAgger
# round 3 (collect_dagger3.yaml: stage 6 drove 70 % of the highway steps) as one more source, the same loss weights
# and car share as stage 6 (the car's 5 sources of 48 drawn 4x: 32 % of the navigation samples).
#   navlab train experiments/navfom_multi/train_stage7.yaml     (resumable; the recipe runs it after DAgger round 3)
name: navfom_multi_stage7
data: [data/navfom_tiny, data/navfom_multi, data/navfom_tiny_towers_dagger, data/navfom_tiny_towers_dagger2,
       data/navfom_tiny_towers_dagger3, data/navfom_multi_dagger, data/navfom_multi_dagger2, data/navfom_multi_dagger3]
out: runs/train/navfom_multi_stage7
model:
  checkpoint: runs/train/navfom_multi_stage6/model
seed: 7
steps: 400
batch_size: 64
micro_batches: 4
qa_fraction: 0.125
lr: 0.0005
min_lr_ratio: 0.1
warmup_steps: 20
weight_decay: 0.01
grad_clip: 1.0
budget: 1024
max_cameras: 8
sampling: source
source_weights: {car: 4}
alpha_task: model
nav_weights: {car: [1.0, 10.0, 1.0, 10.0]}
feature_cache: auto
val_fraction: 0.03
log_every: 10
val_every: 200
ckpt_every: 100
threads: 2
