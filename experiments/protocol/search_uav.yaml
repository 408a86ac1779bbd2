# The real-world protocol's search cases (30, experiments/protocol/cases/search.yaml) on the UAV, flying at 1.2 m
# (task.altitude): object search: find the named object, out of sight at the start (success: stop within 1 m with it
# in view).
# Episode i runs case i; the case fixes the room, furniture, start and targets, so the seed changes nothing
# but what a policy draws.   navlab run experiments/protocol/search_uav.yaml
name: protocol_search_uav
seed: 0
episodes: 30
scene:
  type: protocol
  cases: search
robot:
  type: uav
controller:
  type: se3
policy:
  type: expert
  spacing: 0.4          # [m] indoors a UAV plans 3.2 m ahead, not the 8 m outdoor horizon
task:
  type: protocol
runner:
  policy_hz: 2
  max_time_s: 90
