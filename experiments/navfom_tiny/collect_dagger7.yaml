# DAgger round 7 for navfom-tiny, with counterfactual instructions as in rounds 5 and 6: stage 1g's model
# (train_dagger6.yaml) drives half of the steps; the expert stops 0.5 m inside the 1 m success radius, as in
# round 6; 300 point-goal episodes as well. Front camera only; seeds 2600+ (training), disjoint from the
# validation seed 11 and the held-out seed 7. 1,380 episodes, 76,429 rows, ~18 min; it trains stage 1h, a side
# branch (README).
#   navlab collect experiments/navfom_tiny/collect_dagger7.yaml      (after train_dagger6.yaml, ~18 min)
name: navfom_tiny_dagger7
out: data/navfom_tiny_dagger7
seed: 8
workers: 2
shard_episodes: 8
sources:
  - name: wheeled_objectnav
    experiment: studio_wheeled_objectnav.yaml
    episodes: 1000
    seed: 2600
    overrides: [policy.stop_margin=0.5]
  - name: quadruped_objectnav
    experiment: studio_quadruped_objectnav.yaml
    episodes: 80
    seed: 2602
    overrides: [policy.stop_margin=0.5]
  # point goal again: rounds 2-6 were object goal only, and 1g's point-goal rows fell (README)
  - {name: wheeled_pointnav, experiment: studio_wheeled_pointnav.yaml, episodes: 200, seed: 2601}
  - {name: quadruped_pointnav, experiment: studio_quadruped_pointnav.yaml, episodes: 100, seed: 2603}
rig: {cameras: [1, 1]}
learner: {checkpoint: runs/train/navfom_tiny_dagger6/model, probability: 0.5}
qa: {image_per_episode: 2, video_per_episode: 1}
counterfactual: {instructions: 2}
