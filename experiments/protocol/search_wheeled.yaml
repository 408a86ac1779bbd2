# The real-world protocol's search cases (30, experiments/protocol/cases/search.yaml) on the wheeled body: object
# search: find the named object, out of sight at the start (success: stop within 1 m with it in view).
# Episode i runs case i; the case fixes the room, furniture, start and targets, so the seed changes nothing
# but what a policy draws.   navlab run experiments/protocol/search_wheeled.yaml
name: protocol_search_wheeled
seed: 0
episodes: 30
scene:
  type: protocol
  cases: search
robot:
  type: wheeled
policy:
  type: expert
task:
  type: protocol
runner:
  policy_hz: 2
  max_time_s: 90
