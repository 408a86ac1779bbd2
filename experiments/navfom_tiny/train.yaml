# Training navfom-tiny, stage 1 (then DAgger rounds: train_dagger*.yaml), on CPU from the demonstrations of
# collect.yaml: the tiny preset (DINOv2 + SigLIP towers frozen at their seeded random init; trainable
# projector, TVI, 2-layer Qwen2, planning head), nav + QA co-training with L = 10 L_nav + L_QA.
# Stage 1 sees the front camera only with a short history (budget 160: ~160 tokens a sample): with the full
# 1-8 camera sequences (300-770 tokens) the tiny model stayed on the mean plan for 1000 steps, with short
# ones it starts using the image within ~100 steps (measured on the earlier 3-room data; README, "Data,
# training and the shipped checkpoint").
#   navlab collect experiments/navfom_tiny/collect.yaml
#   navlab train experiments/navfom_tiny/train.yaml             (or --nproc 2: torchrun, gloo)
#   navlab collect experiments/navfom_tiny/collect_dagger.yaml  ->  navlab train .../train_dagger.yaml
#   navlab collect experiments/navfom_tiny/collect_dagger2.yaml ->  navlab train .../train_dagger2.yaml
#   navlab collect experiments/navfom_tiny/collect_dagger3.yaml ->  navlab train .../train_dagger3.yaml
#   navlab collect experiments/navfom_tiny/collect_dagger4.yaml ->  navlab train .../train_dagger4.yaml
#   navlab collect experiments/navfom_tiny/collect_dagger5.yaml ->  navlab train .../train_dagger5.yaml
#   navlab collect experiments/navfom_tiny/collect_dagger6.yaml ->  navlab train .../train_dagger6.yaml
#   cp runs/train/navfom_tiny_dagger6/model/* lab/navfom/checkpoints/navfom-tiny/   (1g: best on validate.yaml)
name: navfom_tiny
data: [data/navfom_tiny]
out: runs/train/navfom_tiny
model:
  preset: tiny
  init_seed: 0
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
