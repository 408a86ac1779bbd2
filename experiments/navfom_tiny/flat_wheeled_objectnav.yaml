# Object-goal navigation in a 3-room 8 x 6 m flat, the wheeled robot: a harder held-out benchmark than the
# studio navfom-tiny is trained in (the target is often in another room; evaluate.yaml reports it too).
name: flat_wheeled_objectnav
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
  type: object_goal
  success_radius: 1.0
  min_distance: 2.0
runner:
  policy_hz: 2
  max_time_s: 60
