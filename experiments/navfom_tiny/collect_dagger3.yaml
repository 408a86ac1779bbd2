# DAgger round 3 for navfom-tiny: stage 1c's model (train_dagger2.yaml) drives half of the steps, the expert
# labels every step. Front camera only, as stage 1 trains. Seeds 2200+ (training), disjoint from the
# validation seed 11 and the held-out seed 7.
#   navlab collect experiments/navfom_tiny/collect_dagger3.yaml      (after train_dagger2.yaml, ~6 min)
name: navfom_tiny_dagger3
out: data/navfom_tiny_dagger3
seed: 4
workers: 2
shard_episodes: 8
sources:
  - {name: wheeled_objectnav, experiment: studio_wheeled_objectnav.yaml, episodes: 600, seed: 2200}
  - {name: quadruped_objectnav, experiment: studio_quadruped_objectnav.yaml, episodes: 60, seed: 2202}
rig: {cameras: [1, 1]}
learner: {checkpoint: runs/train/navfom_tiny_dagger2/model, probability: 0.5}
qa: {image_per_episode: 2, video_per_episode: 1}
