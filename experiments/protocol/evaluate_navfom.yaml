# The shipped NavFoM alone on the 110-case protocol, every body that runs faster than real time (wheeled,
# quadruped template, the UAV at 1.2 m), one front camera and four cameras: the cells the multi-body checkpoint
# is judged on (VLN SR, object search SR, tracking TR; four cameras within 5 points of one). The expert's ceiling
# and the multibody A1 are in evaluate.yaml.
#   navlab evaluate experiments/protocol/evaluate_navfom.yaml            (660 episodes; ~1 h on 2 cores)
#   navlab evaluate experiments/protocol/evaluate_navfom.yaml --quick    (2 cases a cell)
name: protocol_navfom
seed: 7
episodes: 30
quick_episodes: 2
out: runs/eval
metrics: [sr, spl, ndtw, tr, cr]
policies:
  navfom: {type: navfom, checkpoint: navfom-tiny, threads: 1}
rigs:
  1 cam:
    - {azimuth_deg: 0, height: 1.0, pitch_deg: -10, hfov_deg: 90}
  4 cams:
    - {azimuth_deg: 0, height: 1.0, pitch_deg: -10, hfov_deg: 90}
    - {azimuth_deg: 90, height: 1.0, pitch_deg: -10, hfov_deg: 90}
    - {azimuth_deg: 180, height: 1.0, pitch_deg: -10, hfov_deg: 90}
    - {azimuth_deg: -90, height: 1.0, pitch_deg: -10, hfov_deg: 90}
tasks:
  - {name: vln_wheeled, experiment: vln_wheeled.yaml, episodes: 50}
  - {name: search_wheeled, experiment: search_wheeled.yaml}
  - {name: tracking_wheeled, experiment: tracking_wheeled.yaml}
  - {name: vln_quadruped, experiment: vln_quadruped.yaml, episodes: 50}
  - {name: search_quadruped, experiment: search_quadruped.yaml}
  - {name: tracking_quadruped, experiment: tracking_quadruped.yaml}
  - {name: vln_uav, experiment: vln_uav.yaml, episodes: 50}
  - {name: search_uav, experiment: search_uav.yaml}
  - {name: tracking_uav, experiment: tracking_uav.yaml}
