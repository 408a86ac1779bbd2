# A car through highway-env's two-lane roundabout (entering from the south, leaving straight across) among
# vehicles that enter, circulate and leave with IDM / MOBIL, 15 s at an 8 m/s cruise. Same loop as
# driving_highway.yaml: expert plans at 2 Hz, 8 poses 0.5 s apart, nuPlan's LQR at 10 Hz, 6 cameras.
name: driving_roundabout
seed: 0
episodes: 10
scene:
  type: driving
  scenario: roundabout
  exit: straight
  duration: 15
robot:
  type: car
controller:
  type: lqr
policy:
  type: expert
task:
  type: driving
runner:
  policy_hz: 2
  max_time_s: 25
  stuck_time_s: 20
output:
  plot: true
