# The multi-body NavFoM, stage 4: continue stage 3 (train_stage3.yaml) for 400 steps with its first DAgger round
# (collect_dagger.yaml: stage 3 drove half of the steps on every body, protocol task and the highway, the expert
# labelled all of them) added to the mixture as nine more sources. The planning head keeps stage 3's fitted scales
# (`alpha_task: model`), so the targets of the earlier sets do not move.
#   navlab train experiments/navfom_multi/train_stage4.yaml     (resumable; the recipe runs it after the DAgger round)
name: navfom_multi_stage4
data: [data/navfom_tiny, data/navfom_multi, data/navfom_tiny_towers_dagger, data/navfom_tiny_towers_dagger2,
       data/navfom_tiny_towers_dagger3, data/navfom_multi_dagger]
out: runs/train/navfom_multi_stage4
model:
  checkpoint: runs/train/navfom_multi_stage3/model
seed: 3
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
