# The multi-body NavFoM, stage 5: continue stage 4 (train_stage4.yaml) for 400 steps with the second DAgger round
# (collect_dagger2.yaml: stage 4 drove half of the steps with the car's plans retimed along their path, so the
# car kept highway speed; most of the round is the car and the studio object goal with 1-8 cameras) added to
# the mixture as eleven more sources. The planning head keeps the fitted scales of stage 3 (`alpha_task: model`).
#   navlab train experiments/navfom_multi/train_stage5.yaml     (resumable; the recipe runs it after DAgger round 2)
name: navfom_multi_stage5
data: [data/navfom_tiny, data/navfom_multi, data/navfom_tiny_towers_dagger, data/navfom_tiny_towers_dagger2,
       data/navfom_tiny_towers_dagger3, data/navfom_multi_dagger, data/navfom_multi_dagger2]
out: runs/train/navfom_multi_stage5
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
feature_cache: auto
val_fraction: 0.03
log_every: 10
val_every: 200
ckpt_every: 100
threads: 2
