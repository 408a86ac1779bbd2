# Point-goal flight in a 3-room flat (Drake quadrotor, SE(3) control, front/left/right/rear cameras).
name: tiny_uav_pointnav
seed: 0
episodes: 20
scene:
  type: indoor
  rooms: 3
  size: [8.0, 6.0]
  furniture_per_room: 2
robot:
  type: uav
controller:
  type: se3
policy:
  type: expert
  spacing: 0.4
task:
  type: point_goal
  success_radius: 1.0
  min_distance: 2.0
  max_distance: 8.0
  altitude: [1.0, 1.7]
runner:
  policy_hz: 2
  max_time_s: 60
