# The real-world protocol's vln cases (50, experiments/protocol/cases/vln.yaml) on the UAV, flying at 1.2 m
# (task.altitude): VLN: follow the instruction's route past a landmark and stop next to the goal object (success
# within 1 m of its footprint; nDTW against the route).
# Episode i runs case i; the case fixes the room, furniture, start and targets, so the seed changes nothing
# but what a policy draws.   navlab run experiments/protocol/vln_uav.yaml
name: protocol_vln_uav
seed: 0
episodes: 50
scene:
  type: protocol
  cases: vln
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
  max_time_s: 60
