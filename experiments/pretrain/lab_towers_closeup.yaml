# Ablation of the corpus's views (docs/navfom.md, "Vision towers"): lab_towers.yaml with 30 % of the training views
# of apartments and studios framed on one object at a narrow FoV (corpus.closeup: a higher-resolution look at the
# same meshes, where the rigs' 75-120 deg leave a chair a few patches; the district's landmarks get about 8 %, as few
# free points lie within 3 m of one). Held-out shards are unchanged.
#   navlab pretrain experiments/pretrain/lab_towers_closeup.yaml --stage corpus
#   navlab pretrain experiments/pretrain/lab_towers_closeup.yaml --stage dinov2
#   navlab bench probe --towers DIR     (DIR: this run's towers/dinov2 beside the shipped siglip and siglip_text)
name: lab-towers-closeup
out: runs/pretrain/lab-towers-closeup
seed: 0
corpus:
  seed: 0
  kinds: [apartment, studio, district, road]
  scenes_per_kind: 6
  views: 40                 # 4 x 6 x 40 = 960 views a shard; 16 + 1 shards = 16320 views
  image_size: 128
  train_shards: 16          # ~0.03 s a view on an idle core: ~5 min with 2 workers; 1.8 GB in memory (dinov2)
  eval_shards: 1            # held-out scene seeds
  workers: 2
  closeup: 0.3              # of the training views of every kind but the road (module lab.pretrain.corpus)
siglip:
  steps: 6000              # ~0.14 s a step on 2 idle cores: ~14 min
  batch_size: 64
  lr: 0.001
  min_lr_ratio: 0.05
  warmup_steps: 200
  weight_decay: 0.05
  betas: [0.9, 0.98]
  grad_clip: 1.0
  tower: {num_hidden_layers: 2, num_attention_heads: 4, image_size: 128, hidden_size: 64, intermediate_size: 128,
          patch_size: 16, vision_use_head: false}
  text: {hidden_size: 64, intermediate_size: 128, num_hidden_layers: 2, num_attention_heads: 4,
         max_position_embeddings: 40}
  embed_dim: 64
  init_logit_scale: 2.302585092994046   # log 10 (SigLIP)
  init_logit_bias: -10.0
  augment:
    crop_scale: [0.8, 1.0]  # light: captions name objects and their sides
    crop_ratio: [0.75, 1.3333333333333333]
    flip: true              # the caption's left / right are swapped with the image
    brightness: 0.3
    contrast: 0.3
    saturation: 0.3
    hue: 0.0                # colours are in the captions
dinov2:
  steps: 3000              # ~0.37 s a step (two views, student + teacher) on 2 idle cores: ~19 min
  batch_size: 32
  lr: 0.001
  min_lr_ratio: 0.05
  warmup_steps: 200
  weight_decay: 0.04
  betas: [0.9, 0.98]
  grad_clip: 3.0
  objectives: [dense, pooled, dino]
  category_weight: 1.0
  colour_weight: 1.0
  depth_weight: 1.0
  pooled_weight: 1.0
  pooled_grids: [1, 2]        # the whole view and NavFoM's coarse 2 x 2 grid
  dino_weight: 1.0
  object_weight: 5.0          # object patches vs structure (~95 % of patches) in the category / colour CE
  prototypes: 256
  head_hidden: 256
  head_bottleneck: 64
  student_temp: 0.1
  teacher_temp: 0.04
  center_momentum: 0.9
  momentum: 0.99              # EMA horizon ~100 steps at the start (DINO: 0.996 for ~10^5 steps), cosine to 1
  export: teacher
  tower: {num_hidden_layers: 2, num_attention_heads: 4, image_size: 128, hidden_size: 64, mlp_ratio: 2,
          patch_size: 8}
  augment:
    crop_scale: [0.5, 1.0]
    crop_ratio: [0.75, 1.3333333333333333]
    flip: true
    brightness: 0.3
    contrast: 0.3
    saturation: 0.3
    hue: 0.0                # colours are dense labels
threads: 2                  # torch threads; on cores another job is using, 1 was 5-14x faster than 2 (measured)
log_every: 10
eval_every: 500
ckpt_every: 250
keep_checkpoints: 2
eval_views: 256
