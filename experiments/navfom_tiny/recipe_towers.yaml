# navfom-tiny with the lab-pretrained vision towers, by one resumable command: demonstrations, stage 1, one DAgger
# round with counterfactual instructions, stage 1b, and the held-out table beside the random-tower checkpoint.
#   navlab recipe experiments/navfom_tiny/recipe_towers.yaml            (rerun to resume; --status to see)
# The towers themselves come from experiments/pretrain/lab_towers.yaml (shipped in lab/navfom/towers).
name: navfom_tiny_towers
out: runs/recipe
stages:
  - {name: demos, collect: collect.yaml}
  - {name: stage1, train: train_towers.yaml}
  - {name: dagger1, collect: collect_towers_dagger.yaml}
  - {name: stage1b, train: train_towers_dagger.yaml}
  - {name: held_out, evaluate: evaluate_towers.yaml}
