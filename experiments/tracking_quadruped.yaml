# Target tracking with the quadruped (template fidelity): the same three-room flat, person and distractors as
# tracking_wheeled. The A1 trots up to 1 m/s, so it keeps up with a 0.4-0.5 m/s walker more easily; its
# camera is 0.3 m up.
name: tracking_quadruped
seed: 0
episodes: 20
scene:
  type: indoor
  rooms: 3
  size: [12.0, 9.0]
  door_width: 1.4
  furniture_per_room: 2
robot:
  type: quadruped
  fidelity: template
controller:
  type: twist_tracker
policy:
  type: expert
task:
  type: tracking
  distractors: 2
  speed: [0.4, 0.5]
  band: [1.0, 3.0]
  follow_distance: 1.3
runner:
  policy_hz: 2
  max_time_s: 60
  stuck_time_s: 60
