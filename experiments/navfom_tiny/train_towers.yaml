# Training navfom-tiny, stage 1, with the vision towers pretrained on lab renders (lab/navfom/towers, from
# experiments/pretrain/lab_towers.yaml) instead of the preset's frozen random ones: the same data, steps and
# schedule as train.yaml; only the towers differ (still frozen, as the paper freezes DINOv2 and SigLIP).
#   navlab pretrain experiments/pretrain/lab_towers.yaml        (only to remake the shipped towers)
#   navlab collect experiments/navfom_tiny/collect.yaml
#   navlab train experiments/navfom_tiny/train_towers.yaml
#   navlab collect experiments/navfom_tiny/collect_towers_dagger.yaml -> navlab train .../train_towers_dagger.yaml
name: navfom_tiny_towers
data: [data/navfom_tiny]
out: runs/train/navfom_tiny_towers
model:
  preset: tiny
  init_seed: 0
  overrides: {dinov2_path: lab-dinov2, siglip_path: lab-siglip}
seed: 0
steps: 2400
batch_size: 64
micro_batches: 4
qa_fraction: 0.125
lr: 0.001
min_lr_ratio: 0.1
warmup_steps: 50
weight_decay: 0.01
grad_clip: 1.0
budget: 160
max_cameras: 1
feature_cache: auto
val_fraction: 0.03
log_every: 10
val_every: 400
ckpt_every: 400
threads: 2
