# DAgger round 3 of the multi-body NavFoM, the car only: stage 6's model (train_stage6.yaml) drives 70 % of the
# planning steps on the highway, the expert labels every step. Stage 6 is the first stage that keeps its lane in
# most validation episodes (13 of 20) and whose plans turn back against a heading error (-8.6 m/rad, the expert
# -34.6), so the learner can now drive long enough to reach the states it lacks labels for: a car a few tenths of
# a metre off its lane centre at speed, pointing 0.05 rad away. Seed 3300, disjoint from every other collection and
# evaluation seed.
#   navlab collect experiments/navfom_multi/collect_dagger3.yaml      (resumable; after train_stage6.yaml)
name: navfom_multi_dagger3
out: data/navfom_multi_dagger3
seed: 3
workers: 2
shard_episodes: 16
sources:
  - {name: car_highway, experiment: ../driving_highway.yaml, episodes: 160, seed: 3300, rig: {enabled: false}}
noise: {probability: 0.0}
learner: {checkpoint: runs/train/navfom_multi_stage6/model, probability: 0.7}
qa: {image_per_episode: 2, video_per_episode: 1}
