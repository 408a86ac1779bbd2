# The multi-body NavFoM on the paper's 110-case protocol (the cells of the issue's table), beside the shipped
# navfom-tiny: wheeled, quadruped template, UAV at 1.2 m; one front camera and four cameras. The protocol's test
# cases are not among the training cases (cases/ here: seed 31000; the test cases: seed 20250).
#   navlab evaluate experiments/navfom_multi/evaluate.yaml        (1320 episodes)
name: navfom_multi_protocol
seed: 7
episodes: 30
quick_episodes: 2
out: runs/eval
metrics: [sr, spl, ndtw, tr, cr]
collections: [../navfom_tiny/collect.yaml, collect.yaml, ../navfom_tiny/collect_towers_dagger.yaml,
  ../navfom_tiny/collect_towers_dagger2.yaml, ../navfom_tiny/collect_towers_dagger3.yaml,
  collect_dagger.yaml, collect_dagger2.yaml, collect_dagger3.yaml, collect_dagger4.yaml]
policies:
  navfom-tiny: {type: navfom, checkpoint: navfom-tiny, threads: 1}
  navfom-multi stage4: {type: navfom, checkpoint: runs/train/navfom_multi_stage4/model, threads: 1}
  navfom-multi stage5: {type: navfom, checkpoint: runs/train/navfom_multi_stage5/model, threads: 1}
  navfom-multi stage7: {type: navfom, checkpoint: navfom-multi, threads: 1}  # shipped as navfom-multi
  navfom-multi stage8: {type: navfom, checkpoint: runs/train/navfom_multi_stage8/model, threads: 1}
rigs:
  1 cam:
    - {azimuth_deg: 0, height: 1.0, pitch_deg: -10, hfov_deg: 90}
  4 cams:
    - {azimuth_deg: 0, height: 1.0, pitch_deg: -10, hfov_deg: 90}
    - {azimuth_deg: 90, height: 1.0, pitch_deg: -10, hfov_deg: 90}
    - {azimuth_deg: 180, height: 1.0, pitch_deg: -10, hfov_deg: 90}
    - {azimuth_deg: -90, height: 1.0, pitch_deg: -10, hfov_deg: 90}
tasks:
  - {name: vln_wheeled, experiment: ../protocol/vln_wheeled.yaml, episodes: 50}
  - {name: search_wheeled, experiment: ../protocol/search_wheeled.yaml}
  - {name: tracking_wheeled, experiment: ../protocol/tracking_wheeled.yaml}
  - {name: vln_quadruped, experiment: ../protocol/vln_quadruped.yaml, episodes: 50}
  - {name: search_quadruped, experiment: ../protocol/search_quadruped.yaml}
  - {name: tracking_quadruped, experiment: ../protocol/tracking_quadruped.yaml}
  - {name: vln_uav, experiment: ../protocol/vln_uav.yaml, episodes: 50}
  - {name: search_uav, experiment: ../protocol/search_uav.yaml}
  - {name: tracking_uav, experiment: ../protocol/tracking_uav.yaml}
