# Object-goal navigation with the wheeled robot: 20 episodes, a new apartment each, a random target object.
name: wheeled_objectnav
seed: 1
episodes: 20
scene:
  type: indoor
  rooms: 5
  size: [10.0, 8.0]
  furniture_per_room: 3
robot:
  type: wheeled
controller:
  type: unicycle
  rate_hz: 50
policy:
  type: expert
task:
  type: object_goal
  success_radius: 1.0
  min_distance: 3.0
runner:
  policy_hz: 2
  max_time_s: 90
timing:
  grid_points: 50
output:
  dir: runs
