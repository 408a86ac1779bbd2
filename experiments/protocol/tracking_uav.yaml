# The real-world protocol's tracking cases (30, experiments/protocol/cases/tracking.yaml) on the UAV, flying at 1.2
# m (task.altitude): person tracking among distractors (TR: share of the episode following within 1-3 m with the
# person in view; success: following at the end).
# Episode i runs case i; the case fixes the room, furniture, start and targets, so the seed changes nothing
# but what a policy draws.   navlab run experiments/protocol/tracking_uav.yaml
name: protocol_tracking_uav
seed: 0
episodes: 30
scene:
  type: protocol
  cases: tracking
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
  stuck_time_s: 60
