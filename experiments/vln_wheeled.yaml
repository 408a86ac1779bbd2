# Vision-and-language navigation (R2R / VLN-CE style) with the wheeled robot: a route of 2-4 rooms, 5-20 m,
# described by a generated instruction ("turn around and leave the bedroom, walk past the blue couch and stop
# next to the kitchen table"); success is a stop within 3 m of the route's end, nDTW is against the route.
name: vln_wheeled
seed: 0
episodes: 20
scene:
  type: indoor
  rooms: 5
  size: [10.0, 8.0]
  furniture_per_room: 3
robot:
  type: wheeled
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
