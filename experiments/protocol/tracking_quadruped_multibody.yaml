# The real-world protocol's tracking cases (30, experiments/protocol/cases/tracking.yaml) on the quadruped_multibody
# body: person tracking among distractors (TR: share of the episode following within 1-3 m with the person in view;
# success: following at the end).
# Episode i runs case i; the case fixes the room, furniture, start and targets, so the seed changes nothing
# but what a policy draws.   navlab run experiments/protocol/tracking_quadruped_multibody.yaml
name: protocol_tracking_quadruped_multibody
seed: 0
episodes: 30
scene:
  type: protocol
  cases: tracking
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
  stuck_time_s: 60
