# Demonstrations navfom-tiny is trained on: the expert drives every body through one-room 6 x 5 m studios with
# four pieces of furniture (on the ground it finds objects with its cameras only: it turns left on the spot
# until one sees the object, then goes to it), with a new randomised camera rig per episode (1-8 cameras,
# 0.6-1.5 m, HFoV 75-120 deg; UAVs front/left/right/rear), one sample per planning step (2 Hz), DART-style plan
# noise on 30 % of the steps, QA pairs from the scene. The ground object-goal sources are mostly front-camera
# only: their expert then sees exactly what stage 1 of training (one camera) sees, so its labels follow from
# the frames; the _multicam source keeps the paper's 1-8 cameras for stage 2.
# Training seeds (1000+) are disjoint from the evaluation seeds in evaluate.yaml.
#   navlab collect experiments/navfom_tiny/collect.yaml      (~20 min on 2 cores; resumable)
name: navfom_tiny_demos
out: data/navfom_tiny
seed: 0
workers: 2
shard_episodes: 32
sources:
  - {name: wheeled_objectnav, experiment: studio_wheeled_objectnav.yaml, episodes: 2500, seed: 1000, rig: {cameras: [1, 1]}}
  - {name: wheeled_objectnav_multicam, experiment: studio_wheeled_objectnav.yaml, episodes: 300, seed: 1006}
  - {name: wheeled_pointnav, experiment: studio_wheeled_pointnav.yaml, episodes: 200, seed: 1001}
  - {name: quadruped_objectnav, experiment: studio_quadruped_objectnav.yaml, episodes: 300, seed: 1002, rig: {cameras: [1, 1]}}
  - {name: quadruped_pointnav, experiment: studio_quadruped_pointnav.yaml, episodes: 100, seed: 1003}
  - {name: uav_objectnav, experiment: studio_uav_objectnav.yaml, episodes: 150, seed: 1004}
  - {name: uav_pointnav, experiment: studio_uav_pointnav.yaml, episodes: 100, seed: 1005}
noise: {probability: 0.3, yaw_deg: 25, lateral: 0.3}
qa: {image_per_episode: 4, video_per_episode: 1}
