# The multi-body NavFoM, stage 3: continue stage 2 (train_stage2.yaml) on the same mixture with the planning head's
# scales fitted to the data (`alpha_task: fit`, lab.training.alpha). Stages 1 and 2 used the paper's table: the
# lab's UAV plans (99th percentile 2.2 m forward, 2.4 rad of turn, no climb in the protocol room) used under 30 % of
# the head's 7.9 m range and could not turn past 1.04 rad, and the highway car's (97 m) were cut at 50.8 m.
# Fitted on this mixture's training split: indoor (0.98, 0.65, -, 2.09), UAV (2.21, 1.78, 0.1, 2.35), car (96.7,
# 13.5, -, 0.46).
#   navlab train experiments/navfom_multi/train_stage3.yaml     (resumable; the recipe runs it after stage 2)
name: navfom_multi_stage3
data: [data/navfom_tiny, data/navfom_multi, data/navfom_tiny_towers_dagger, data/navfom_tiny_towers_dagger2,
       data/navfom_tiny_towers_dagger3]
out: runs/train/navfom_multi_stage3
model:
  checkpoint: runs/train/navfom_multi_stage2/model
seed: 2
steps: 800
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
alpha_task: fit
feature_cache: auto
val_fraction: 0.03
log_every: 10
val_every: 400
ckpt_every: 100
threads: 2
