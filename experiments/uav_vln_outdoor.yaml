# Aerial VLN (OpenUAV style) with the quadrotor over a 100 m city district: "take off, fly past the white dome
# and land on top of the red tower". The landing point hovers 2.5 m above the landmark's top; success is the stop
# plan within 5 m of it (3-D geodesic; OpenUAV's 20 m scaled to this district, see lab.tasks.uav_vln). The
# ceiling is raised to 50 m so the 35-40 m tower can be landed on.
name: uav_vln_outdoor
seed: 0
episodes: 20
scene:
  type: outdoor
  size: 100.0
  blocks: 4
  ceiling: 50.0
robot:
  type: uav
controller:
  type: se3
policy:
  type: expert
task:
  type: uav_vln
  success_radius: 5.0
  min_distance: 20.0
  max_distance: 150.0
  altitude: [2.0, 8.0]
  hover: 2.5
runner:
  policy_hz: 2
  max_time_s: 150
