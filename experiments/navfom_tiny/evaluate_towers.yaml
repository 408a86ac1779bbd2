# The lab-tower checkpoints against the random-tower one in the same run: wheeled studio object goal, one front
# camera, held-out seed 7 (evaluate.yaml's), 50 episodes. The stages are training outputs (train_towers.yaml,
# train_towers_dagger.yaml; recipe_towers.yaml runs them all): train them first. navfom-tiny (random towers)
# and navfom-tiny-towers (stage 1c, lab towers) are shipped.
#   navlab evaluate experiments/navfom_tiny/evaluate_towers.yaml        (~6 min on 2 cores)
name: navfom_tiny_towers
seed: 7
episodes: 50
quick_episodes: 2
out: runs/eval
collections: [collect.yaml, collect_dagger.yaml, collect_dagger2.yaml, collect_dagger3.yaml, collect_dagger4.yaml,
  collect_dagger5.yaml, collect_dagger6.yaml, collect_towers_dagger.yaml,
  collect_towers_dagger2.yaml, collect_towers_dagger3.yaml]
data: [data/navfom_tiny, data/navfom_tiny_towers_dagger, data/navfom_tiny_towers_dagger2, data/navfom_tiny_towers_dagger3]
policies:
  navfom-tiny: {type: navfom, checkpoint: navfom-tiny, threads: 1}
  lab-towers stage1: {type: navfom, checkpoint: runs/train/navfom_tiny_towers/model, threads: 1}
  lab-towers stage1b: {type: navfom, checkpoint: runs/train/navfom_tiny_towers_dagger/model, threads: 1}
  navfom-tiny-towers: {type: navfom, checkpoint: navfom-tiny-towers, threads: 1}  # stage 1c, shipped
rigs:
  1 cam:
    - {azimuth_deg: 0, height: 1.0, pitch_deg: -10, hfov_deg: 90}
tasks:
  - {name: wheeled_objectnav, experiment: studio_wheeled_objectnav.yaml}
