# The real-world protocol's search cases (30, experiments/protocol/cases/search.yaml) on the quadruped_multibody
# body: object search: find the named object, out of sight at the start (success: stop within 1 m with it in view).
# Episode i runs case i; the case fixes the room, furniture, start and targets, so the seed changes nothing
# but what a policy draws.   navlab run experiments/protocol/search_quadruped_multibody.yaml
name: protocol_search_quadruped_multibody
seed: 0
episodes: 30
scene:
  type: protocol
  cases: search
robot:
  type: quadruped
  fidelity: multibody
controller:
  type: twist_tracker
  rate_hz: 50
policy:
  type: expert
task:
  type: protocol
runner:
  policy_hz: 2
  max_time_s: 90
