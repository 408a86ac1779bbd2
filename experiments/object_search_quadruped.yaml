# Open-vocabulary object search with the quadruped (template fidelity). Its camera sits 0.3 m up, so low
# furniture hides more of the room than from the wheeled robot's 0.6 m mast: the expert explores longer.
name: object_search_quadruped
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
  type: object_search
  success_radius: 1.0
  min_distance: 3.0
  view_range: 5.0
runner:
  policy_hz: 2
  max_time_s: 150
