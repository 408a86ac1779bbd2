# Demonstrations of the multi-body NavFoM (stage "demos" of recipe.yaml): the expert on every body and every task
# of the paper's real-world protocol, drawn from training cases (cases/: 300 VLN, 200 object search, 200 person
# tracking, the protocol's 5 x 5 m room and samplers from seed 31000, none of the 110 test cases), plus highway
# driving from the car's six cameras. Ground bodies get a new rig every episode (1-8 cameras, 0.6-1.5 m, HFoV
# 75-120 deg), the UAV the paper's front / left / right / rear rig, the car its own six. DART-style plan noise on 30 %
# of the steps; image and video QA from each scene. Object goal comes from the navfom-tiny demonstrations
# (experiments/navfom_tiny/collect.yaml), which training reads beside this set. Seeds 3000+ are disjoint from
# navfom-tiny's (1000+, 2000+) and from every evaluation seed. Run from the repository root (case paths are
# relative to it):
#   navlab collect experiments/navfom_multi/collect.yaml      (resumable)
name: navfom_multi_demos
out: data/navfom_multi
seed: 0
workers: 2
shard_episodes: 32
sources:
  - {name: wheeled_vln, experiment: ../protocol/vln_wheeled.yaml, episodes: 600, seed: 3000,
     overrides: [scene.cases=experiments/navfom_multi/cases/vln.yaml]}
  - {name: wheeled_search, experiment: ../protocol/search_wheeled.yaml, episodes: 400, seed: 3001,
     overrides: [scene.cases=experiments/navfom_multi/cases/search.yaml]}
  - {name: wheeled_tracking, experiment: ../protocol/tracking_wheeled.yaml, episodes: 400, seed: 3002,
     overrides: [scene.cases=experiments/navfom_multi/cases/tracking.yaml]}
  - {name: quadruped_vln, experiment: ../protocol/vln_quadruped.yaml, episodes: 300, seed: 3003,
     overrides: [scene.cases=experiments/navfom_multi/cases/vln.yaml]}
  - {name: quadruped_search, experiment: ../protocol/search_quadruped.yaml, episodes: 200, seed: 3004,
     overrides: [scene.cases=experiments/navfom_multi/cases/search.yaml]}
  - {name: quadruped_tracking, experiment: ../protocol/tracking_quadruped.yaml, episodes: 200, seed: 3005,
     overrides: [scene.cases=experiments/navfom_multi/cases/tracking.yaml]}
  - {name: uav_vln, experiment: ../protocol/vln_uav.yaml, episodes: 300, seed: 3006,
     overrides: [scene.cases=experiments/navfom_multi/cases/vln.yaml]}
  - {name: uav_search, experiment: ../protocol/search_uav.yaml, episodes: 200, seed: 3007,
     overrides: [scene.cases=experiments/navfom_multi/cases/search.yaml]}
  - {name: uav_tracking, experiment: ../protocol/tracking_uav.yaml, episodes: 200, seed: 3008,
     overrides: [scene.cases=experiments/navfom_multi/cases/tracking.yaml]}
  - {name: car_highway, experiment: ../driving_highway.yaml, episodes: 100, seed: 3009, rig: {enabled: false}}
  # the collection's 25 deg heading noise puts the car off the road within a second at highway speed (84 of the 100
  # episodes above end off_road after 17 steps on average): the car's own, small noise keeps it on the road
  - {name: car_highway_dart, experiment: ../driving_highway.yaml, episodes: 200, seed: 3010, rig: {enabled: false},
     noise: {probability: 0.3, yaw_deg: 3, lateral: 0.3}}
noise: {probability: 0.3, yaw_deg: 25, lateral: 0.3}
qa: {image_per_episode: 4, video_per_episode: 1}
