# Training navfom-tiny, stage 2a: a fresh model with a 4-layer Qwen2 backbone (the tiny preset has 2), trained
# from scratch on the demonstrations and all four DAgger rounds at once (DAgger's aggregate data set), front
# camera only with a short history. The towers differ from the 2-layer model's (the init order draws them after
# the backbone), so the feature cache is built once more.
#   navlab collect experiments/navfom_tiny/collect.yaml, then collect_dagger{,2,3,4}.yaml in turn
#   navlab train experiments/navfom_tiny/train_aggregate.yaml
name: navfom_tiny_aggregate
data:
  - data/navfom_tiny
  - data/navfom_tiny_dagger
  - data/navfom_tiny_dagger2
  - data/navfom_tiny_dagger3
  - data/navfom_tiny_dagger4
out: runs/train/navfom_tiny_aggregate
model:
  preset: tiny
  init_seed: 0
  overrides:
    llm: {num_hidden_layers: 4}  # merged into the preset's Qwen2 config
seed: 6
steps: 3600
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
val_every: 600
ckpt_every: 600
threads: 2
