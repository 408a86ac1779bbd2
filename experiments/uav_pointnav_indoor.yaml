# A quadrotor (Drake's QuadrotorPlant dynamics) flies to a point in an apartment at 1.0-1.7 m altitude,
# through doorways, over low furniture. Its four cameras (front, left, right, rear) are what NavFoM sees.
name: uav_pointnav_indoor
seed: 0
episodes: 10
scene:
  type: indoor
  rooms: 4
  size: [10.0, 8.0]
robot:
  type: uav
controller:
  type: se3
policy:
  type: expert
  spacing: 0.4          # [m] indoors a UAV plans 3.2 m ahead, not the paper's 8 m outdoor horizon
task:
  type: point_goal
  success_radius: 1.0
  min_distance: 3.0
  max_distance: 15.0
  altitude: [1.0, 1.7]
runner:
  policy_hz: 2
  max_time_s: 60
