# Validation of the multi-body checkpoint against the shipped ones on the wheeled studio object goal, the task
# navfom-tiny is the default for (validation seed 11: every choice of the recipe is made here, never on seed 7):
#   navlab evaluate experiments/navfom_multi/validate.yaml        # writes runs/val/navfom_multi_val
name: navfom_multi_val
seed: 11
episodes: 50
quick_episodes: 2
out: runs/val
collections: [../navfom_tiny/collect.yaml, collect.yaml, ../navfom_tiny/collect_towers_dagger.yaml,
  ../navfom_tiny/collect_towers_dagger2.yaml, ../navfom_tiny/collect_towers_dagger3.yaml,
  collect_dagger.yaml, collect_dagger2.yaml, collect_dagger3.yaml, collect_dagger4.yaml]
policies:
  navfom-tiny: {type: navfom, checkpoint: navfom-tiny, threads: 1}
  navfom-multi stage4: {type: navfom, checkpoint: runs/train/navfom_multi_stage4/model, threads: 1}
  navfom-multi stage5: {type: navfom, checkpoint: runs/train/navfom_multi_stage5/model, threads: 1}
  navfom-multi stage5b: {type: navfom, checkpoint: runs/train/navfom_multi_stage5b/model, threads: 1}
  navfom-multi stage6: {type: navfom, checkpoint: runs/train/navfom_multi_stage6/model, threads: 1}
  navfom-multi stage7: {type: navfom, checkpoint: navfom-multi, threads: 1}  # shipped as navfom-multi
  navfom-multi stage8: {type: navfom, checkpoint: runs/train/navfom_multi_stage8/model, threads: 1}
  navfom-multi stage8b: {type: navfom, checkpoint: runs/train/navfom_multi_stage8b/model, threads: 1}
rigs:
  1 cam:
    - {azimuth_deg: 0, height: 1.0, pitch_deg: -10, hfov_deg: 90}
  4 cams:
    - {azimuth_deg: 0, height: 1.0, pitch_deg: -10, hfov_deg: 90}
    - {azimuth_deg: 90, height: 1.0, pitch_deg: -10, hfov_deg: 90}
    - {azimuth_deg: 180, height: 1.0, pitch_deg: -10, hfov_deg: 90}
    - {azimuth_deg: -90, height: 1.0, pitch_deg: -10, hfov_deg: 90}
tasks:
  - {name: wheeled_objectnav, experiment: ../navfom_tiny/studio_wheeled_objectnav.yaml}
