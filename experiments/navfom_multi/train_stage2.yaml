# The multi-body NavFoM, stage 2: continue stage 1 (train.yaml) with every body x task weighed the same.
# Stage 1 drew steps uniformly, so the protocol's person tracking (94 k of the 151 k multi-body steps) dominated and
# the object goal that navfom-tiny-towers drove was lost (validation SR 37 -> 0 %). Here `sampling: source` draws
# a source (dataset x source name: 27 of them) uniformly and then one of its steps, and the lab-tower chain's three
# object-goal DAgger rounds join the mixture. Every dataset already has the lab towers' feature cache, so nothing
# is encoded again.
#   navlab train experiments/navfom_multi/train_stage2.yaml     (resumable; the recipe runs it after stage 1)
name: navfom_multi_stage2
data: [data/navfom_tiny, data/navfom_multi, data/navfom_tiny_towers_dagger, data/navfom_tiny_towers_dagger2,
       data/navfom_tiny_towers_dagger3]
out: runs/train/navfom_multi_stage2
model:
  checkpoint: runs/train/navfom_multi/model
seed: 1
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
feature_cache: auto
val_fraction: 0.03
log_every: 10
val_every: 400
ckpt_every: 200
threads: 2
