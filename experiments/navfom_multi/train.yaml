# The multi-body NavFoM, stage 1: fine-tune navfom-tiny-towers (the lab-pretrained towers, frozen) on the
# navfom-tiny demonstrations (studio object goal and point goal on every body) together with the multi-body ones
# (the protocol's VLN, object search and tracking on wheeled, quadruped and UAV; highway driving), with the
# paper's camera randomisation from the start: up to all 8 cameras a sample under a 1024-token BATS budget
# (8 cameras: 520 current-frame tokens + 12 history frames; 4 cameras: 38; 1 camera: 191).
# Measured on 2 free cores: the feature cache of the multi-body set (602 k images of 136 k steps, 12 GB) 25 min;
# a step of 64 samples 3.4-4 s: the 800 steps ran 51 min (16.6 samples/s), a checkpoint every 200.
#   navlab train experiments/navfom_multi/train.yaml     (resumable; the recipe runs it after its demos)
name: navfom_multi
data: [data/navfom_tiny, data/navfom_multi]
out: runs/train/navfom_multi
model:
  preset: tiny
  checkpoint: navfom-tiny-towers
seed: 0
steps: 800
batch_size: 64
micro_batches: 4
qa_fraction: 0.125
lr: 0.0005
min_lr_ratio: 0.1
warmup_steps: 50
weight_decay: 0.01
grad_clip: 1.0
budget: 1024
max_cameras: 8
feature_cache: auto
val_fraction: 0.03
log_every: 10
val_every: 400
ckpt_every: 200
threads: 2
