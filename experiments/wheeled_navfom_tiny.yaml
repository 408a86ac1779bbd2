# navfom-tiny, the NavFoM checkpoint shipped with the lab (trained on CPU from lab demonstrations, see
# experiments/navfom_tiny), drives the wheeled robot with its front camera (the rig it was trained with) to a
# named object in a 6 x 5 m studio.
# `policy: {type: navfom}` alone loads it; `checkpoint: null` runs the tiny preset with random weights.
name: wheeled_navfom_tiny
seed: 7
episodes: 5
scene:
  type: indoor
  rooms: 1
  size: [6.0, 5.0]
  furniture_per_room: 4
robot:
  type: wheeled
  cameras:
    - {azimuth_deg: 0, height: 1.0, pitch_deg: -10, hfov_deg: 90}
policy:
  type: navfom
  checkpoint: navfom-tiny
task:
  type: object_goal
  success_radius: 1.0
  min_distance: 2.0
runner:
  policy_hz: 2
  max_time_s: 40
