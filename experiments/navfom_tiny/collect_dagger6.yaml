# DAgger round 6 for navfom-tiny, with counterfactual instructions as in round 5: stage 1f's model
# (train_dagger5.yaml) drives half of the steps; the expert stops 0.5 m inside the 1 m success radius (stage 1f
# stopped 1.0-1.5 m from the named object in 9 of 100 validation episodes). Front camera only; seeds 2500+
# (training), disjoint from the validation seed 11 and the held-out seed 7.
#   navlab collect experiments/navfom_tiny/collect_dagger6.yaml      (after train_dagger5.yaml, ~7 min)
name: navfom_tiny_dagger6
out: data/navfom_tiny_dagger6
seed: 7
workers: 2
shard_episodes: 8
sources:
  - name: wheeled_objectnav
    experiment: studio_wheeled_objectnav.yaml
    episodes: 1000
    seed: 2500
    overrides: [policy.stop_margin=0.5]
  - name: quadruped_objectnav
    experiment: studio_quadruped_objectnav.yaml
    episodes: 80
    seed: 2502
    overrides: [policy.stop_margin=0.5]
rig: {cameras: [1, 1]}
learner: {checkpoint: runs/train/navfom_tiny_dagger5/model, probability: 0.5}
qa: {image_per_episode: 2, video_per_episode: 1}
counterfactual: {instructions: 2}
