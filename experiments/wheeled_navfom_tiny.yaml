# The NavFoM policy (tiny preset) driving the wheeled robot. Without a trained checkpoint the weights are
# random, so this checks the execution stack (cameras -> NavFoM -> toppra -> controller -> physics), not the
# model's skill; set policy.checkpoint to a directory made by NavFoM.save_pretrained to run a trained one.
name: wheeled_navfom_tiny
seed: 0
episodes: 2
scene:
  type: indoor
  rooms: 3
robot:
  type: wheeled
  cameras:
    - {azimuth_deg: 0, height: 0.6, pitch_deg: -10}
    - {azimuth_deg: 90, height: 0.6, pitch_deg: -10}
    - {azimuth_deg: 180, height: 0.6, pitch_deg: -10}
    - {azimuth_deg: 270, height: 0.6, pitch_deg: -10}
policy:
  type: navfom
  preset: tiny
  budget: 2048
  bats_mode: deterministic
task:
  type: object_goal
runner:
  max_time_s: 20
