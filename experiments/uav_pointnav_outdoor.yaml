# A quadrotor flies to a point in a 100 m city district (buildings 6-30 m, trees, landmarks), planning in 3-D
# around and over obstacles. Waypoints use the paper's UAV scale (alpha_task x = 7.93 m over 8 waypoints).
name: uav_pointnav_outdoor
seed: 0
episodes: 20
scene:
  type: outdoor
  size: 100.0
  blocks: 4
robot:
  type: uav
controller:
  type: se3
policy:
  type: expert
task:
  type: point_goal
  success_radius: 3.0
  min_distance: 15.0
  max_distance: 80.0
  altitude: [2.0, 12.0]
runner:
  policy_hz: 2
  max_time_s: 120
