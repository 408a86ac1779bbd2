# quadruped objectnav in a 6 x 5 m studio (one room, four pieces of furniture): the navfom-tiny benchmark.
name: studio_quadruped_objectnav
seed: 0
episodes: 20
scene:
  type: indoor
  rooms: 1
  size: [6.0, 5.0]
  furniture_per_room: 4
robot:
  type: quadruped
policy:
  type: expert
task:
  type: object_goal
  success_radius: 1.0
  min_distance: 2.0
  expert_view: cameras  # the expert explores until a camera sees the object: imitable from frames
runner:
  policy_hz: 2
  max_time_s: 40
