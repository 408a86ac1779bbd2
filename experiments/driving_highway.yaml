# A car on highway-env's 4-lane highway in traffic (30 IDM/MOBIL vehicles) for 30 s. The expert plans 8 poses
# 0.5 s apart (highway-env's IDM speed and MOBIL lane changes, the car's alpha_task scale) at 2 Hz, as nuScenes /
# NAVSIM do; each plan is timed through those instants, tracked by nuPlan's LQR at 10 Hz on highway-env's
# kinematic bicycle, and seen by a 6-camera nuScenes-style rig rendered from the PyBullet mirror of the road.
# Scored by open-loop L2 / collision rate against the expert and a PDM-style closed-loop score (lab.metrics.driving).
name: driving_highway
seed: 0
episodes: 20
scene:
  type: driving
  scenario: highway
  lanes: 4
  vehicles: 30
  duration: 30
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
  max_time_s: 40
  stuck_time_s: 20
output:
  plot: true
