# The multi-body NavFoM, stage 8b: stage 8 (train_stage8.yaml) at 0.4x its learning rate (2e-4), the same data,
# shares and steps. Stage 8 lost most of what stage 7 had gained on the car (validation, 50 episodes: SR 90 -> 64 %,
# PDMS 0.82 -> 0.57, at-fault collisions 8 -> 20 %), so this run keeps closer to stage 7's weights while it learns
# from DAgger round 4.
#   navlab train experiments/navfom_multi/train_stage8b.yaml     (resumable; the recipe runs it after stage 8)
name: navfom_multi_stage8b
data: [data/navfom_tiny, data/navfom_multi, data/navfom_tiny_towers_dagger, data/navfom_tiny_towers_dagger2,
       data/navfom_tiny_towers_dagger3, data/navfom_multi_dagger, data/navfom_multi_dagger2, data/navfom_multi_dagger3,
       data/navfom_multi_dagger4]
out: runs/train/navfom_multi_stage8b
model:
  checkpoint: runs/train/navfom_multi_stage7/model
seed: 8
steps: 400
batch_size: 64
micro_batches: 4
qa_fraction: 0.125
lr: 0.0002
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
