# Validation of a navfom-tiny training run in closed loop, on seed 11 (neither training's 1000+/2000+/2100+/
# 2200+/2300+/2400+/2500+ nor the held-out test seed 7 of evaluate.yaml): what stop thresholds and checkpoints
# are chosen on. The stages' checkpoints are the training runs' outputs (runs/train/...): train them first.
#   navlab evaluate experiments/navfom_tiny/validate.yaml      (~4 min a stage on 2 cores, measured for 1h)
# Every stage is front-camera only.
name: navfom_tiny_val
seed: 11
episodes: 100
quick_episodes: 2
out: runs/val
collections: [collect.yaml, collect_dagger.yaml, collect_dagger2.yaml, collect_dagger3.yaml, collect_dagger4.yaml,
  collect_dagger5.yaml, collect_dagger6.yaml, collect_towers_dagger.yaml,
  collect_towers_dagger2.yaml, collect_towers_dagger3.yaml]
data: [data/navfom_tiny, data/navfom_tiny_dagger, data/navfom_tiny_dagger2, data/navfom_tiny_dagger3, data/navfom_tiny_dagger4, data/navfom_tiny_dagger5, data/navfom_tiny_dagger6]
policies:
  stage1: {type: navfom, checkpoint: runs/train/navfom_tiny/model, threads: 1}
  stage1b: {type: navfom, checkpoint: runs/train/navfom_tiny_dagger/model, threads: 1}
  stage1c: {type: navfom, checkpoint: runs/train/navfom_tiny_dagger2/model, threads: 1}
  stage1d: {type: navfom, checkpoint: runs/train/navfom_tiny_dagger3/model, threads: 1}
  stage1e: {type: navfom, checkpoint: runs/train/navfom_tiny_dagger4/model, threads: 1}
  stage1f: {type: navfom, checkpoint: runs/train/navfom_tiny_dagger5/model, threads: 1}
  stage1g: {type: navfom, checkpoint: runs/train/navfom_tiny_dagger6/model, threads: 1}
  stage1h: {type: navfom, checkpoint: runs/train/navfom_tiny_dagger7/model, threads: 1}
rigs:
  1 cam:
    - {azimuth_deg: 0, height: 1.0, pitch_deg: -10, hfov_deg: 90}
tasks:
  - {name: wheeled_objectnav, experiment: studio_wheeled_objectnav.yaml}
  - {name: wheeled_pointnav, experiment: studio_wheeled_pointnav.yaml, episodes: 20}
  - {name: quadruped_pointnav, experiment: studio_quadruped_pointnav.yaml, episodes: 20}
