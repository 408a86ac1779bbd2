# DAgger round for navfom-tiny (Ross et al., 2011): stage 1's model (train.yaml) drives half of the steps,
# the expert labels every step, so the data covers the states the learner drifts into (walls, wrong turns)
# with the expert's way out. Front camera only for the object goals (as stage 1 trains), 1-4 cameras for the
# point goal. Seeds 2000+ (training), disjoint from evaluate.yaml's 7.
#   navlab collect experiments/navfom_tiny/collect_dagger.yaml      (after train.yaml)
name: navfom_tiny_dagger
out: data/navfom_tiny_dagger
seed: 1
workers: 2
shard_episodes: 8
sources:
  - {name: wheeled_objectnav, experiment: studio_wheeled_objectnav.yaml, episodes: 600, seed: 2000, rig: {cameras: [1, 1]}}
  - {name: wheeled_pointnav, experiment: studio_wheeled_pointnav.yaml, episodes: 40, seed: 2001}
  - {name: quadruped_objectnav, experiment: studio_quadruped_objectnav.yaml, episodes: 60, seed: 2002, rig: {cameras: [1, 1]}}
rig: {cameras: [1, 4]}
learner: {checkpoint: runs/train/navfom_tiny/model, probability: 0.5}
qa: {image_per_episode: 2, video_per_episode: 1}
