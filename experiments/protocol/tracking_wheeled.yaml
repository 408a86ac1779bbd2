# The real-world protocol's tracking cases (30, experiments/protocol/cases/tracking.yaml) on the wheeled body:
# person tracking among distractors (TR: share of the episode following within 1-3 m with the person in view;
# success: following at the end).
# Episode i runs case i; the case fixes the room, furniture, start and targets, so the seed changes nothing
# but what a policy draws.   navlab run experiments/protocol/tracking_wheeled.yaml
name: protocol_tracking_wheeled
seed: 0
episodes: 30
scene:
  type: protocol
  cases: tracking
robot:
  type: wheeled
policy:
  type: expert
task:
  type: protocol
runner:
  policy_hz: 2
  max_time_s: 60
  stuck_time_s: 60
