# Target tracking, hard mode: the two distractors wear the target's shirt colour, so only following the same
# person through time tells them apart. Otherwise as tracking_wheeled.
name: tracking_wheeled_hard
seed: 0
episodes: 20
scene:
  type: indoor
  rooms: 3
  size: [12.0, 9.0]
  door_width: 1.4
  furniture_per_room: 2
robot:
  type: wheeled
policy:
  type: expert
task:
  type: tracking
  distractors: 2
  hard: true
  speed: [0.4, 0.5]
  band: [1.0, 3.0]
  follow_distance: 1.3
runner:
  policy_hz: 2
  max_time_s: 60
  stuck_time_s: 60
