# The multi-body NavFoM, stage 6: stage 4 (train_stage4.yaml) continued on stage 5's mixture with the car's lateral
# and yaw errors weighted 10x (as stage 5b) and each car source drawn 4x as often as any other source
# (`source_weights`): the car's 4 sources of 47 become 27 % of the navigation samples instead of 9 %. Stage 5b's
# weighted loss turned the car's plans toward its lane a little (heading response -2.1 m/rad against the expert's
# -34.6, scripts/heading_response.py); this stage asks whether more of the car's samples buy the rest. Set before any
# evaluation, judged on validate_driving.yaml and validate.yaml.
#   navlab train experiments/navfom_multi/train_stage6.yaml     (resumable; the recipe runs it after stage 5b)
name: navfom_multi_stage6
data: [data/navfom_tiny, data/navfom_multi, data/navfom_tiny_towers_dagger, data/navfom_tiny_towers_dagger2,
       data/navfom_tiny_towers_dagger3, data/navfom_multi_dagger, data/navfom_multi_dagger2]
out: runs/train/navfom_multi_stage6
model:
  checkpoint: runs/train/navfom_multi_stage4/model
seed: 6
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
