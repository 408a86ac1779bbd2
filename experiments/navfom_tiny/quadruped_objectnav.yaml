# Object-goal navigation in a 3-room flat, the quadruped (template): the environment navfom-tiny is trained and
# evaluated on (training seeds in collect.yaml, held-out seeds in evaluate.yaml).
name: tiny_quadruped_objectnav
seed: 0
episodes: 20
scene:
  type: indoor
  rooms: 3
  size: [8.0, 6.0]
  furniture_per_room: 2
robot:
  type: quadruped
policy:
  type: expert
task:
  type: object_goal
  success_radius: 1.0
  min_distance: 2.0
runner:
  policy_hz: 2
  max_time_s: 60
