# DAgger round 4 for navfom-tiny: stage 1c's model (train_dagger2.yaml) drives half of the steps, an expert that
# stops 0.5 m inside the 1 m success radius (0.3 m before) labels every step. Stage 1c stopped at the edge of the
# radius: on validation its successes stopped 0.68-0.98 m from the object and 5 of its misses 1.07-1.57 m.
# Front camera only; seeds 2300+ (training), disjoint from the validation seed 11 and the held-out seed 7.
#   navlab collect experiments/navfom_tiny/collect_dagger4.yaml      (after train_dagger2.yaml, ~12 min)
name: navfom_tiny_dagger4
out: data/navfom_tiny_dagger4
seed: 5
workers: 2
shard_episodes: 8
sources:
  - name: wheeled_objectnav
    experiment: studio_wheeled_objectnav.yaml
    episodes: 1000
    seed: 2300
    overrides: [policy.stop_margin=0.5]
  - name: quadruped_objectnav
    experiment: studio_quadruped_objectnav.yaml
    episodes: 80
    seed: 2302
    overrides: [policy.stop_margin=0.5]
rig: {cameras: [1, 1]}
learner: {checkpoint: runs/train/navfom_tiny_dagger2/model, probability: 0.5}
qa: {image_per_episode: 2, video_per_episode: 1}
