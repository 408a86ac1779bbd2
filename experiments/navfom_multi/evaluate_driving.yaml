# Highway driving from the car's own six cameras with the multi-body checkpoint, NavFoM beside the expert:
#   navlab evaluate experiments/navfom_multi/evaluate_driving.yaml          # writes runs/eval/navfom_multi_driving
# Seed 7: the held-out check counts these scenes in both demonstration files (none; a test checks it).
# Columns: PDMS (the PDM-style score) and AFC, the share of episodes with an at-fault collision.
name: navfom_multi_driving
seed: 7
episodes: 20
quick_episodes: 2
out: runs/eval
metrics: [sr, pdms, afc, cr]
collections: [../navfom_tiny/collect.yaml, collect.yaml, ../navfom_tiny/collect_towers_dagger.yaml,
  ../navfom_tiny/collect_towers_dagger2.yaml, ../navfom_tiny/collect_towers_dagger3.yaml,
  collect_dagger.yaml, collect_dagger2.yaml, collect_dagger3.yaml, collect_dagger4.yaml]
policies:
  expert: {type: expert}
  navfom-multi stage3: {type: navfom, checkpoint: runs/train/navfom_multi_stage3/model, threads: 1}
  navfom-multi stage4: {type: navfom, checkpoint: runs/train/navfom_multi_stage4/model, threads: 1}
  navfom-multi stage5: {type: navfom, checkpoint: runs/train/navfom_multi_stage5/model, threads: 1}
  navfom-multi stage5b: {type: navfom, checkpoint: runs/train/navfom_multi_stage5b/model, threads: 1}
  navfom-multi stage6: {type: navfom, checkpoint: runs/train/navfom_multi_stage6/model, threads: 1}
  navfom-multi stage7: {type: navfom, checkpoint: navfom-multi, threads: 1}  # shipped as navfom-multi
rigs:
  six cams: null            # the car's nuScenes-style rig
tasks:
  - {name: highway, experiment: ../driving_highway.yaml}
