# The multi-body NavFoM, stage 5b: stage 5 (train_stage5.yaml) with the car's lateral and yaw errors weighted 10x
# in the navigation loss (`nav_weights`). In the head's units (alpha_task) the car's labels at 4 s have a median
# lateral offset of 0.085 and yaw of 0.037, so a 1 m lateral error cost 0.005 and stage 5's plans ignored the
# car's heading although a linear probe reads it from the towers' features (docs/navfom.md). Weight 10 on the
# squared error is a 3.2x scale of those two dims; set before any evaluation, judged on validate_driving.yaml.
#   navlab train experiments/navfom_multi/train_stage5b.yaml     (resumable; the recipe runs it after DAgger round 2)
name: navfom_multi_stage5b
data: [data/navfom_tiny, data/navfom_multi, data/navfom_tiny_towers_dagger, data/navfom_tiny_towers_dagger2,
       data/navfom_tiny_towers_dagger3, data/navfom_multi_dagger, data/navfom_multi_dagger2]
out: runs/train/navfom_multi_stage5b
model:
  checkpoint: runs/train/navfom_multi_stage4/model
seed: 5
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
alpha_task: model
nav_weights: {car: [1.0, 10.0, 1.0, 10.0]}
feature_cache: auto
val_fraction: 0.03
log_every: 10
val_every: 200
ckpt_every: 100
threads: 2
