# The multi-body NavFoM, stage 8: stage 7 (train_stage7.yaml) continued for 400 steps with DAgger round 4
# (collect_dagger4.yaml: stage 7 drove 80 % of the steps of the car, the UAV and the ground bodies' VLN and search)
# as eight more sources. The car keeps its share (6 sources of 56 drawn 5x: 32 %); the UAV's 14 sources are drawn
# 2x (30 %, from 17 %), since the UAV ends most protocol episodes against a wall; the ground bodies get the rest (38 %).
#   navlab train experiments/navfom_multi/train_stage8.yaml     (resumable; the recipe runs it after DAgger round 4)
name: navfom_multi_stage8
data: [data/navfom_tiny, data/navfom_multi, data/navfom_tiny_towers_dagger, data/navfom_tiny_towers_dagger2,
       data/navfom_tiny_towers_dagger3, data/navfom_multi_dagger, data/navfom_multi_dagger2, data/navfom_multi_dagger3,
       data/navfom_multi_dagger4]
out: runs/train/navfom_multi_stage8
model:
  checkpoint: runs/train/navfom_multi_stage7/model
seed: 8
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
source_weights: {car: 5, uav: 2}
alpha_task: model
nav_weights: {car: [1.0, 10.0, 1.0, 10.0]}
feature_cache: auto
val_fraction: 0.03
log_every: 10
val_every: 200
ckpt_every: 100
threads: 2
