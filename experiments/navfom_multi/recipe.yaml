# One NavFoM for every body (the multi-body co-training recipe), by one resumable command:
#   navlab recipe experiments/navfom_multi/recipe.yaml            (rerun to resume; --status to see)
# Stages: the multi-body demonstrations (collect.yaml; the navfom-tiny demonstrations come from
# experiments/navfom_tiny/collect.yaml, which the recipe runs first so a fresh machine has them), stage 1
# (train.yaml), validation on the wheeled studio object goal beside navfom-tiny (validate.yaml, seed 11), highway
# driving from the car's six cameras (evaluate_driving.yaml) and the protocol table (evaluate.yaml). DAgger rounds
# follow once stage 1's tables say which bodies and tasks need them. Stage 2 (train_stage2.yaml) adds the object-goal
# DAgger rounds of the lab-tower chain (experiments/navfom_tiny/recipe_towers.yaml) to the mixture, so the recipe
# runs the parts of that chain they need first (on a machine that has them, each is a quick no-op: collections skip
# committed episodes, training stops at its last checkpoint). Stage 3 (train_stage3.yaml) continues stage 2 on the
# same mixture with the planning head's scales fitted to the data (`alpha_task: fit`); stage 3 then drives the first
# multi-body DAgger round (collect_dagger.yaml), and stage 4 (train_stage4.yaml) trains on it beside the rest. Stage 4
# drives the second round (collect_dagger2.yaml, the car at highway speed now that its plans are retimed, and the
# object goal with 1-8 cameras), and stage 5 (train_stage5.yaml) trains on it; stage 5b (train_stage5b.yaml) is
# stage 5 with the car's lateral and yaw errors weighted 10x in the loss, and stage 6 (train_stage6.yaml) adds to
# that a 4x share of the car's samples (`source_weights`). Stage 6 drives the third round, the car only
# (collect_dagger3.yaml), and stage 7 (train_stage7.yaml) continues stage 6 on it. Stage 7 drives the fourth round
# (collect_dagger4.yaml: the car, the UAV and the ground bodies' VLN and search), and stage 8 (train_stage8.yaml)
# continues stage 7 on it; stage 8b (train_stage8b.yaml) is stage 8 at a lower learning rate. The car is validated
# on seed 11 (validate_driving.yaml) and judged held out on seed 7 (evaluate_driving.yaml).
name: navfom_multi
out: runs/recipe
stages:
  - {name: tiny_demos, collect: ../navfom_tiny/collect.yaml}
  - {name: demos, collect: collect.yaml}
  - {name: stage1, train: train.yaml}
  - {name: towers_stage1, train: ../navfom_tiny/train_towers.yaml}
  - {name: towers_dagger1, collect: ../navfom_tiny/collect_towers_dagger.yaml}
  - {name: towers_stage1b, train: ../navfom_tiny/train_towers_dagger.yaml}
  - {name: towers_dagger2, collect: ../navfom_tiny/collect_towers_dagger2.yaml}
  - {name: towers_dagger3, collect: ../navfom_tiny/collect_towers_dagger3.yaml}
  - {name: stage2, train: train_stage2.yaml}
  - {name: stage3, train: train_stage3.yaml}
  - {name: dagger1, collect: collect_dagger.yaml}
  - {name: stage4, train: train_stage4.yaml}
  - {name: dagger2, collect: collect_dagger2.yaml}
  - {name: stage5, train: train_stage5.yaml}
  - {name: stage5b, train: train_stage5b.yaml}
  - {name: stage6, train: train_stage6.yaml}
  - {name: dagger3, collect: collect_dagger3.yaml}
  - {name: stage7, train: train_stage7.yaml}
  - {name: dagger4, collect: collect_dagger4.yaml}
  - {name: stage8, train: train_stage8.yaml}
  - {name: stage8b, train: train_stage8b.yaml}
  - {name: validate, evaluate: validate.yaml}
  - {name: validate_driving, evaluate: validate_driving.yaml}
  - {name: driving, evaluate: evaluate_driving.yaml}
  - {name: protocol, evaluate: evaluate.yaml}
