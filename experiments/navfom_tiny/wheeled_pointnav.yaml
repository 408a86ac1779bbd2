# Point-goal navigation in a 3-room flat, the wheeled robot: the environment navfom-tiny is trained and
# evaluated on (training seeds in collect.yaml, held-out seeds in evaluate.yaml).
name: tiny_wheeled_pointnav
seed: 0
episodes: 20
scene:
  type: indoor
  rooms: 3
  size: [8.0, 6.0]
  furniture_per_room: 2
robot:
  type: wheeled
policy:
  type: expert
task:
  type: point_goal
  success_radius: 1.0
  min_distance: 2.0
  max_distance: 8.0
runner:
  policy_hz: 2
  max_time_s: 60
