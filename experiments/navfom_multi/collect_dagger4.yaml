# DAgger round 4 of the multi-body NavFoM: stage 7's model (train_stage7.yaml) drives 80 % of the planning steps,
# the expert labels every step. Two targets, each where stage 7 fails on validation:
# - the car: on 50 validation episodes stage 7 still drifts past the edge lane's centre or closes on the car ahead
#   (4 collisions, 3 episodes off the road or with a corner off it). With the learner at 80 % the car reaches
#   those states more often than round 3 (70 %, a weaker learner) did.
# - the UAV: it ends most protocol episodes against the room's walls (2.5 m high obstacles) at its 1.1 m altitude.
#   Flown by the learner, it reaches the last metre before a wall, where the expert's labels turn it back.
# The ground bodies' VLN and search, where stage 7 reaches 10-30 %, get a smaller share. Seeds 3400-3407, disjoint
# from every other collection and evaluation seed.
#   navlab collect experiments/navfom_multi/collect_dagger4.yaml      (resumable; after train_stage7.yaml)
name: navfom_multi_dagger4
out: data/navfom_multi_dagger4
seed: 4
workers: 2
shard_episodes: 16
sources:
  - {name: car_highway, experiment: ../driving_highway.yaml, episodes: 160, seed: 3400, rig: {enabled: false}}
  - {name: uav_vln, experiment: ../protocol/vln_uav.yaml, episodes: 80, seed: 3401,
     overrides: [scene.cases=experiments/navfom_multi/cases/vln.yaml]}
  - {name: uav_search, experiment: ../protocol/search_uav.yaml, episodes: 60, seed: 3402,
     overrides: [scene.cases=experiments/navfom_multi/cases/search.yaml]}
  - {name: uav_tracking, experiment: ../protocol/tracking_uav.yaml, episodes: 30, seed: 3403,
     overrides: [scene.cases=experiments/navfom_multi/cases/tracking.yaml]}
  - {name: wheeled_vln, experiment: ../protocol/vln_wheeled.yaml, episodes: 40, seed: 3404,
     overrides: [scene.cases=experiments/navfom_multi/cases/vln.yaml]}
  - {name: quadruped_vln, experiment: ../protocol/vln_quadruped.yaml, episodes: 40, seed: 3405,
     overrides: [scene.cases=experiments/navfom_multi/cases/vln.yaml]}
  - {name: wheeled_search, experiment: ../protocol/search_wheeled.yaml, episodes: 30, seed: 3406,
     overrides: [scene.cases=experiments/navfom_multi/cases/search.yaml]}
  - {name: quadruped_search, experiment: ../protocol/search_quadruped.yaml, episodes: 30, seed: 3407,
     overrides: [scene.cases=experiments/navfom_multi/cases/search.yaml]}
noise: {probability: 0.0}
learner: {checkpoint: runs/train/navfom_multi_stage7/model, probability: 0.8}
qa: {image_per_episode: 2, video_per_episode: 1}
