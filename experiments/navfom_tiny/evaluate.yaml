# Closed-loop evaluation of navfom-tiny on held-out scenes: seed 7 here, training sources use seeds
# 1000-1006, 2000-2002, 2100-2102, 2200-2202, 2300-2302, 2400-2402 and 2500-2502 (collect.yaml,
# collect_dagger*.yaml), and the run checks that no evaluated scene seed occurs in the training data: from the
# collection files (works on a fresh clone) and from the datasets where they have been collected. The studio
# tasks are the ones navfom-tiny is trained on; the 3-room flat is harder.
# Every task runs as a sweep over policy x rig (local process pool; --ray for Ray).
#   navlab evaluate experiments/navfom_tiny/evaluate.yaml           (~35 min on 2 cores)
#   navlab evaluate experiments/navfom_tiny/evaluate.yaml --quick   (2 episodes per cell)
name: navfom_tiny
seed: 7
episodes: 10
quick_episodes: 2
out: runs/eval
collections: [collect.yaml, collect_dagger.yaml, collect_dagger2.yaml, collect_dagger3.yaml, collect_dagger4.yaml,
  collect_dagger5.yaml, collect_dagger6.yaml, collect_towers_dagger.yaml,
  collect_towers_dagger2.yaml, collect_towers_dagger3.yaml]
data: [data/navfom_tiny, data/navfom_tiny_dagger, data/navfom_tiny_dagger2, data/navfom_tiny_dagger3, data/navfom_tiny_dagger4, data/navfom_tiny_dagger5, data/navfom_tiny_dagger6]
policies:
  navfom-tiny: {type: navfom, checkpoint: navfom-tiny, threads: 1}
  expert: {type: expert}
  constant_velocity: {type: constant_velocity}
  random: {type: random}
rigs:
  1 cam:
    - {azimuth_deg: 0, height: 1.0, pitch_deg: -10, hfov_deg: 90}
  4 cams:
    - {azimuth_deg: 0, height: 1.0, pitch_deg: -10, hfov_deg: 90}
    - {azimuth_deg: 90, height: 1.0, pitch_deg: -10, hfov_deg: 90}
    - {azimuth_deg: 180, height: 1.0, pitch_deg: -10, hfov_deg: 90}
    - {azimuth_deg: 270, height: 1.0, pitch_deg: -10, hfov_deg: 90}
tasks:
  # the issue's check; 50 episodes (20 before) for a tighter interval, the first 20 are the same scenes
  - {name: wheeled_objectnav, experiment: studio_wheeled_objectnav.yaml, episodes: 50}
  - {name: wheeled_pointnav, experiment: studio_wheeled_pointnav.yaml}
  - {name: quadruped_objectnav, experiment: studio_quadruped_objectnav.yaml}
  - {name: quadruped_pointnav, experiment: studio_quadruped_pointnav.yaml}
  - {name: uav_objectnav, experiment: studio_uav_objectnav.yaml}
  - {name: uav_pointnav, experiment: studio_uav_pointnav.yaml}
  - {name: wheeled_objectnav_flat, experiment: flat_wheeled_objectnav.yaml, episodes: 20}
