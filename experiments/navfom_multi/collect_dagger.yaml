# DAgger round 1 of the multi-body NavFoM: stage 3's model (train_stage3.yaml) drives half of the planning steps on
# every body and protocol task and on the highway, the expert labels every step, so the data holds the states the
# learner gets itself into (the ground bodies stuck on furniture, the UAV heading for the room's edge, the car
# drifting off the road) and the expert's way out of them. Training cases (cases/), the collection's camera
# randomisation (1-8 cameras for ground bodies, the UAV's four, the car's six); seeds 3100+, disjoint from the
# demonstrations (3000+), navfom-tiny's and every evaluation seed. No plan noise: the learner is the perturbation.
#   navlab collect experiments/navfom_multi/collect_dagger.yaml      (resumable; after train_stage3.yaml)
name: navfom_multi_dagger
out: data/navfom_multi_dagger
seed: 1
workers: 2
shard_episodes: 16
sources:
  - {name: wheeled_vln, experiment: ../protocol/vln_wheeled.yaml, episodes: 120, seed: 3100,
     overrides: [scene.cases=experiments/navfom_multi/cases/vln.yaml]}
  - {name: wheeled_search, experiment: ../protocol/search_wheeled.yaml, episodes: 80, seed: 3101,
     overrides: [scene.cases=experiments/navfom_multi/cases/search.yaml]}
  - {name: wheeled_tracking, experiment: ../protocol/tracking_wheeled.yaml, episodes: 40, seed: 3102,
     overrides: [scene.cases=experiments/navfom_multi/cases/tracking.yaml]}
  - {name: quadruped_vln, experiment: ../protocol/vln_quadruped.yaml, episodes: 80, seed: 3103,
     overrides: [scene.cases=experiments/navfom_multi/cases/vln.yaml]}
  - {name: quadruped_search, experiment: ../protocol/search_quadruped.yaml, episodes: 60, seed: 3104,
     overrides: [scene.cases=experiments/navfom_multi/cases/search.yaml]}
  - {name: uav_vln, experiment: ../protocol/vln_uav.yaml, episodes: 120, seed: 3106,
     overrides: [scene.cases=experiments/navfom_multi/cases/vln.yaml]}
  - {name: uav_search, experiment: ../protocol/search_uav.yaml, episodes: 80, seed: 3107,
     overrides: [scene.cases=experiments/navfom_multi/cases/search.yaml]}
  - {name: uav_tracking, experiment: ../protocol/tracking_uav.yaml, episodes: 40, seed: 3108,
     overrides: [scene.cases=experiments/navfom_multi/cases/tracking.yaml]}
  - {name: car_highway, experiment: ../driving_highway.yaml, episodes: 80, seed: 3109, rig: {enabled: false}}
noise: {probability: 0.0}
learner: {checkpoint: runs/train/navfom_multi_stage3/model, probability: 0.5}
qa: {image_per_episode: 2, video_per_episode: 1}
