# Active visual tracking (EVT-Bench style) with the wheeled robot: "follow the person in the blue shirt". The
# person walks from room to room of a three-room flat at 0.4-0.5 m/s among two distractors in other shirts; the
# episode runs its full minute. TR: share of steps with the person 1-3 m away and in the camera view; SR:
# following at the end; CR: episodes with any contact (scene or people). The stuck test is off (stuck_time_s =
# max_time_s): a follower watching a person who walks round it is waiting, not stuck.
name: tracking_wheeled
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
  hard: false
  speed: [0.4, 0.5]
  band: [1.0, 3.0]
  follow_distance: 1.3
runner:
  policy_hz: 2
  max_time_s: 60
  stuck_time_s: 60
