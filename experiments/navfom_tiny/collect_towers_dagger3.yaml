# DAgger round 3 for navfom-tiny with the pretrained lab towers: stage 1c's model (train_towers_dagger2.yaml,
# shipped as navfom-tiny-towers) drives half of the steps, the expert labels every step; as in rounds 5-7 of the
# random-tower chain every wheeled object-goal episode is stored twice more under two other objects'
# instructions (lab.data.counterfactual), and the expert stops 0.5 m inside the 1 m success radius. Front camera
# only; seeds 2900+ (training), disjoint from the validation seed 11 and the held-out seed 7.
#   navlab collect experiments/navfom_tiny/collect_towers_dagger3.yaml      (after train_towers_dagger2.yaml)
name: navfom_tiny_towers_dagger3
out: data/navfom_tiny_towers_dagger3
seed: 12
workers: 2
shard_episodes: 8
sources:
  - name: wheeled_objectnav
    experiment: studio_wheeled_objectnav.yaml
    episodes: 1000
    seed: 2900
    overrides: [policy.stop_margin=0.5]
  - name: quadruped_objectnav
    experiment: studio_quadruped_objectnav.yaml
    episodes: 80
    seed: 2902
    overrides: [policy.stop_margin=0.5]
  - {name: wheeled_pointnav, experiment: studio_wheeled_pointnav.yaml, episodes: 100, seed: 2901}
rig: {cameras: [1, 1]}
learner: {checkpoint: navfom-tiny-towers, probability: 0.5}
qa: {image_per_episode: 2, video_per_episode: 1}
counterfactual: {instructions: 2}
