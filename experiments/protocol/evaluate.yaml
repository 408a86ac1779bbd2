# The paper's real-world test protocol in the lab: 110 fixed cases in a 5 x 5 m room with furniture (50 VLN, 30
# object search, 30 person tracking among distractors: experiments/protocol/cases/), every case on every body
# (wheeled, quadruped template, quadruped multibody, the UAV flying at 1.2 m) with one front camera and with four
# cameras, NavFoM beside the expert (the ceiling). Columns: SR, SPL, nDTW, TR (tracking rate), CR (collision rate), each with
# its 95 % interval.
#   navlab evaluate experiments/protocol/evaluate.yaml            (all cells; hours on 2 cores)
#   navlab evaluate experiments/protocol/evaluate.yaml --quick    (2 cases a cell)
# The cases fix every position, so `seed` only seeds what the policies draw.
name: protocol
seed: 7
episodes: 30
quick_episodes: 2
out: runs/eval
metrics: [sr, spl, ndtw, tr, cr]
policies:
  expert: {type: expert}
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
  - {name: vln_quadruped_multibody, experiment: vln_quadruped_multibody.yaml, episodes: 50}
  - {name: search_quadruped_multibody, experiment: search_quadruped_multibody.yaml}
  - {name: tracking_quadruped_multibody, experiment: tracking_quadruped_multibody.yaml}
  - {name: vln_uav, experiment: vln_uav.yaml, episodes: 50}
  - {name: search_uav, experiment: search_uav.yaml}
  - {name: tracking_uav, experiment: tracking_uav.yaml}
