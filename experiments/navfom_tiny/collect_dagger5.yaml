# DAgger round 5 for navfom-tiny, with counterfactual instructions: stage 1c's model (train_dagger2.yaml) drives
# half of the steps, the expert labels every step, and every wheeled object-goal episode is stored twice more
# under the instructions of two other objects of its studio, each step labelled by the camera-view expert
# searching for that object along the same frames (lab.data.counterfactual). The same frame then carries
# labels that differ only by the instruction, so "drive to the first large object in view" no longer imitates
# the expert. Front camera only; seeds 2400+ (training), disjoint from the validation seed 11 and the held-out
# seed 7.
#   navlab collect experiments/navfom_tiny/collect_dagger5.yaml      (after train_dagger2.yaml, ~10 min)
name: navfom_tiny_dagger5
out: data/navfom_tiny_dagger5
seed: 6
workers: 2
shard_episodes: 8
sources:
  - {name: wheeled_objectnav, experiment: studio_wheeled_objectnav.yaml, episodes: 1000, seed: 2400}
  - {name: quadruped_objectnav, experiment: studio_quadruped_objectnav.yaml, episodes: 80, seed: 2402}
rig: {cameras: [1, 1]}
learner: {checkpoint: runs/train/navfom_tiny_dagger2/model, probability: 0.5}
qa: {image_per_episode: 2, video_per_episode: 1}
counterfactual: {instructions: 2}
