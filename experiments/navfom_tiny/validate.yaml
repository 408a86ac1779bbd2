# Validation of a navfom-tiny training run in closed loop, on seed 11 (neither training's 1000+/2000+/2100+/2200+/2300+ nor the
# held-out test seed 7 of evaluate.yaml): what stop thresholds and checkpoints are chosen on.
#   navlab evaluate experiments/navfom_tiny/validate.yaml
name: navfom_tiny_val
seed: 11
episodes: 30
quick_episodes: 2
out: runs/val
data: [data/navfom_tiny, data/navfom_tiny_dagger, data/navfom_tiny_dagger2, data/navfom_tiny_dagger3, data/navfom_tiny_dagger4]
policies:
  stage1: {type: navfom, checkpoint: runs/train/navfom_tiny/model, threads: 1}
  stage1b: {type: navfom, checkpoint: runs/train/navfom_tiny_dagger/model, threads: 1}
  stage1c: {type: navfom, checkpoint: runs/train/navfom_tiny_dagger2/model, threads: 1}
  stage1d: {type: navfom, checkpoint: runs/train/navfom_tiny_dagger3/model, threads: 1}
rigs:
  1 cam:
    - {azimuth_deg: 0, height: 1.0, pitch_deg: -10, hfov_deg: 90}
  4 cams:
    - {azimuth_deg: 0, height: 1.0, pitch_deg: -10, hfov_deg: 90}
    - {azimuth_deg: 90, height: 1.0, pitch_deg: -10, hfov_deg: 90}
    - {azimuth_deg: 180, height: 1.0, pitch_deg: -10, hfov_deg: 90}
    - {azimuth_deg: 270, height: 1.0, pitch_deg: -10, hfov_deg: 90}
tasks:
  - {name: wheeled_objectnav, experiment: studio_wheeled_objectnav.yaml}
