# DAgger round 2 for navfom-tiny with the pretrained lab towers: stage 1b's model
# (train_towers_dagger.yaml) drives half of the steps, the expert labels every step; as in rounds 5-7 of the
# random-tower chain every wheeled object-goal episode is stored twice more under two other objects'
# instructions (lab.data.counterfactual), and the expert stops 0.5 m inside the 1 m success radius. Front camera
# only; seeds 2800+ (training), disjoint from the validation seed 11 and the held-out seed 7.
#   navlab collect experiments/navfom_tiny/collect_towers_dagger2.yaml      (after train_towers_dagger.yaml)
name: navfom_tiny_towers_dagger2
out: data/navfom_tiny_towers_dagger2
seed: 10
workers: 2
shard_episodes: 8
sources:
  - name: wheeled_objectnav
    experiment: studio_wheeled_objectnav.yaml
    episodes: 1000
    seed: 2800
    overrides: [policy.stop_margin=0.5]
  - name: quadruped_objectnav
    experiment: studio_quadruped_objectnav.yaml
    episodes: 80
    seed: 2802
    overrides: [policy.stop_margin=0.5]
  - {name: wheeled_pointnav, experiment: studio_wheeled_pointnav.yaml, episodes: 100, seed: 2801}
rig: {cameras: [1, 1]}
learner: {checkpoint: runs/train/navfom_tiny_towers_dagger/model, probability: 0.5}
qa: {image_per_episode: 2, video_per_episode: 1}
counterfactual: {instructions: 2}
