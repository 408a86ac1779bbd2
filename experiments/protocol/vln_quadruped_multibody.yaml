# The real-world protocol's vln cases (50, experiments/protocol/cases/vln.yaml) on the quadruped_multibody body:
# VLN: follow the instruction's route past a landmark and stop next to the goal object (success within 1 m of its
# footprint; nDTW against the route).
# Episode i runs case i; the case fixes the room, furniture, start and targets, so the seed changes nothing
# but what a policy draws.   navlab run experiments/protocol/vln_quadruped_multibody.yaml
name: protocol_vln_quadruped_multibody
seed: 0
episodes: 50
scene:
  type: protocol
  cases: vln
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
  max_time_s: 60
