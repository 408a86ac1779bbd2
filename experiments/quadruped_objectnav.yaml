# Object-goal navigation with a quadruped through its body-twist interface (template fidelity: a reduced-order
# Drake model of how a locomotion controller answers vx, vy, yaw-rate commands, with gait oscillation).
name: quadruped_objectnav
seed: 0
episodes: 10
scene:
  type: indoor
  rooms: 4
  size: [10.0, 8.0]
robot:
  type: quadruped
  fidelity: template
controller:
  type: twist_tracker
  rate_hz: 50
policy:
  type: expert
task:
  type: object_goal
  success_radius: 1.0
runner:
  policy_hz: 2
  max_time_s: 90
