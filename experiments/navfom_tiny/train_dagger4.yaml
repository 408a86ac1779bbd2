# Training navfom-tiny, stage 1e (after collect_dagger4.yaml): stage 1c's model (train_dagger2.yaml) fine-tuned on
# DAgger round 4 alone, whose expert stops 0.5 m inside the success radius: the stop moves deeper without the
# earlier rounds' 0.3 m stops pulling it back. Front camera only, short history. Its stops moved deeper (0.62 m
# from the object on average on validation, 1c's 0.74 m), its SR did not (27 % against 30 % on 60 episodes):
# not in the shipped line, which goes on from 1c with train_dagger5.yaml.
#   navlab collect experiments/navfom_tiny/collect_dagger4.yaml
#   navlab train experiments/navfom_tiny/train_dagger4.yaml
name: navfom_tiny_dagger4
data: [data/navfom_tiny_dagger4]
out: runs/train/navfom_tiny_dagger4
model:
  checkpoint: runs/train/navfom_tiny_dagger2/model
seed: 5
steps: 800
batch_size: 64
micro_batches: 4
qa_fraction: 0.125
lr: 0.0003
min_lr_ratio: 0.1
warmup_steps: 20
weight_decay: 0.01
grad_clip: 1.0
budget: 160
max_cameras: 1
feature_cache: auto
val_fraction: 0.03
log_every: 10
val_every: 200
ckpt_every: 200
threads: 2
