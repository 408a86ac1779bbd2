# VLN with the quadruped (template fidelity: the fitted reduced-order Drake model of the A1's twist response,
# with gait oscillation), tracked through its body-twist interface. Same routes and instructions as
# vln_wheeled; the 0.4 m covering radius keeps it a little further from walls and furniture.
name: vln_quadruped
seed: 0
episodes: 20
scene:
  type: indoor
  rooms: 5
  size: [10.0, 8.0]
  furniture_per_room: 3
robot:
  type: quadruped
  fidelity: template
controller:
  type: twist_tracker
policy:
  type: expert
task:
  type: vln
  success_radius: 3.0
  min_length: 5.0
  max_length: 20.0
  rooms: [2, 4]
runner:
  policy_hz: 2
  max_time_s: 120
