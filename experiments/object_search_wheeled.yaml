# Open-vocabulary object search (HM3D-OVON style) with the wheeled robot: "find the large grey bookcase", "look
# for a couch". The target is out of sight at the start; the expert explores frontiers of what its camera has
# seen until a matching object comes into view. Success: the stop plan within 1 m of it, with it in view.
name: object_search_wheeled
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
  type: object_search
  success_radius: 1.0
  min_distance: 3.0
  view_range: 5.0
runner:
  policy_hz: 2
  max_time_s: 150
