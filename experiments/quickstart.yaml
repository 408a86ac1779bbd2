# Quickstart: a small wheeled robot in procedurally generated apartments goes to a named object
# ("go to the red chair"). The expert plans 8 waypoints every 0.5 s; toppra times each plan under the
# robot's limits; the unicycle controller tracks it at 50 Hz on PyBullet physics.
name: quickstart
seed: 0
episodes: 5
scene:
  type: indoor
  rooms: 5
  size: [10.0, 8.0]
robot:
  type: wheeled
policy:
  type: expert
task:
  type: object_goal
  success_radius: 1.0
runner:
  policy_hz: 2
  max_time_s: 60
output:
  dir: runs
  plot: true
  video: false
