# navfom-tiny with the lab-pretrained vision towers, by one resumable command: demonstrations, stage 1, two DAgger
# rounds with counterfactual instructions (stages 1b, 1c), and the held-out table beside the random-tower
# checkpoint.
#   navlab recipe experiments/navfom_tiny/recipe_towers.yaml            (rerun to resume; --status to see)
# The towers themselves come from experiments/pretrain/lab_towers.yaml (shipped in lab/navfom/towers).
name: navfom_tiny_towers
out: runs/recipe
stages:
  - {name: demos, collect: collect.yaml}
  - {name: stage1, train: train_towers.yaml}
  - {name: dagger1, collect: collect_towers_dagger.yaml}
  - {name: stage1b, train: train_towers_dagger.yaml}
  - {name: dagger2, collect: collect_towers_dagger2.yaml}
  - {name: stage1c, train: train_towers_dagger2.yaml}
  - {name: held_out, evaluate: evaluate_towers.yaml}
