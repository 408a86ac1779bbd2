# DAgger round 2 of the multi-body NavFoM: stage 4's model (train_stage4.yaml) drives half of the planning steps,
# the expert labels every step. Two things changed since round 1 and set its mix:
# - Driving plans that the car cannot keep at their instants are now retimed along their path instead of slowed
#   down uniformly (timing.timed_overrun: retime), so the learner's car keeps highway speed and its own failure
#   shows: it drifts across the lanes and off the road, its plans never turning it back. The car gets the
#   largest share (160 episodes).
# - Every stage scores 0 % on the studio object goal with four cameras: 160 object-goal episodes with the
#   collection's 1-8-camera rigs, beside 80 with the front camera only.
# The protocol tasks keep a smaller share of round 1's. Seeds 3209+, disjoint from every other collection and
# evaluation seed.
#   navlab collect experiments/navfom_multi/collect_dagger2.yaml      (resumable; after train_stage4.yaml)
name: navfom_multi_dagger2
out: data/navfom_multi_dagger2
seed: 2
workers: 2
shard_episodes: 16
sources:
  - {name: car_highway, experiment: ../driving_highway.yaml, episodes: 160, seed: 3209, rig: {enabled: false}}
  - {name: wheeled_objectnav_multicam, experiment: ../navfom_tiny/studio_wheeled_objectnav.yaml, episodes: 160,
     seed: 3210, overrides: [policy.stop_margin=0.5]}
  - {name: wheeled_objectnav, experiment: ../navfom_tiny/studio_wheeled_objectnav.yaml, episodes: 80, seed: 3211,
     overrides: [policy.stop_margin=0.5], rig: {cameras: [1, 1]}}
  - {name: wheeled_vln, experiment: ../protocol/vln_wheeled.yaml, episodes: 60, seed: 3200,
     overrides: [scene.cases=experiments/navfom_multi/cases/vln.yaml]}
  - {name: wheeled_search, experiment: ../protocol/search_wheeled.yaml, episodes: 40, seed: 3201,
     overrides: [scene.cases=experiments/navfom_multi/cases/search.yaml]}
  - {name: wheeled_tracking, experiment: ../protocol/tracking_wheeled.yaml, episodes: 20, seed: 3202,
     overrides: [scene.cases=experiments/navfom_multi/cases/tracking.yaml]}
  - {name: quadruped_vln, experiment: ../protocol/vln_quadruped.yaml, episodes: 40, seed: 3203,
     overrides: [scene.cases=experiments/navfom_multi/cases/vln.yaml]}
  - {name: quadruped_search, experiment: ../protocol/search_quadruped.yaml, episodes: 30, seed: 3204,
     overrides: [scene.cases=experiments/navfom_multi/cases/search.yaml]}
  - {name: uav_vln, experiment: ../protocol/vln_uav.yaml, episodes: 60, seed: 3206,
     overrides: [scene.cases=experiments/navfom_multi/cases/vln.yaml]}
  - {name: uav_search, experiment: ../protocol/search_uav.yaml, episodes: 40, seed: 3207,
     overrides: [scene.cases=experiments/navfom_multi/cases/search.yaml]}
  - {name: uav_tracking, experiment: ../protocol/tracking_uav.yaml, episodes: 20, seed: 3208,
     overrides: [scene.cases=experiments/navfom_multi/cases/tracking.yaml]}
noise: {probability: 0.0}
learner: {checkpoint: runs/train/navfom_multi_stage4/model, probability: 0.5}
qa: {image_per_episode: 2, video_per_episode: 1}
