# Validation of the multi-body NavFoM on the highway, from the car's six cameras, beside the expert:
#   navlab evaluate experiments/navfom_multi/validate_driving.yaml          # writes runs/val/navfom_multi_val_driving
# Seed 11, the validation seed: choices about the car (its timing, its DAgger rounds) are made on this table;
# the held-out one is evaluate_driving.yaml (seed 7). A test checks that no training set holds these scenes.
name: navfom_multi_val_driving
seed: 11
episodes: 20
quick_episodes: 2
out: runs/val
metrics: [sr, pdms, afc, cr]
collections: [../navfom_tiny/collect.yaml, collect.yaml, ../navfom_tiny/collect_towers_dagger.yaml,
  ../navfom_tiny/collect_towers_dagger2.yaml, ../navfom_tiny/collect_towers_dagger3.yaml,
  collect_dagger.yaml, collect_dagger2.yaml, collect_dagger3.yaml, collect_dagger4.yaml]
policies:
  expert: {type: expert}
  navfom-multi stage4: {type: navfom, checkpoint: runs/train/navfom_multi_stage4/model, threads: 1}
  navfom-multi stage5: {type: navfom, checkpoint: runs/train/navfom_multi_stage5/model, threads: 1}
  navfom-multi stage5b: {type: navfom, checkpoint: runs/train/navfom_multi_stage5b/model, threads: 1}
  navfom-multi stage6: {type: navfom, checkpoint: runs/train/navfom_multi_stage6/model, threads: 1}
  navfom-multi stage7: {type: navfom, checkpoint: navfom-multi, threads: 1}  # shipped as navfom-multi
  navfom-multi stage8: {type: navfom, checkpoint: runs/train/navfom_multi_stage8/model, threads: 1}
  navfom-multi stage8b: {type: navfom, checkpoint: runs/train/navfom_multi_stage8b/model, threads: 1}
rigs:
  six cams: null            # the car's nuScenes-style rig
tasks:
  - {name: highway, experiment: ../driving_highway.yaml}
