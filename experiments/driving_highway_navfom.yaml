# navfom-multi, the multi-body NavFoM shipped with the lab (stage 7 of experiments/navfom_multi/recipe.yaml), drives
# the car on highway-env's 4-lane highway in traffic from its six cameras: the setup of driving_highway.yaml with
# the model's plans in place of the expert's. Each plan is retimed along its own path when the car cannot keep its
# instants (timing.timed_overrun: retime), tracked by nuPlan's LQR, and scored PDM-style beside open-loop L2.
#   navlab run experiments/driving_highway_navfom.yaml
name: driving_highway_navfom
seed: 0
episodes: 5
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
  type: navfom
  checkpoint: navfom-multi
  threads: 1
task:
  type: driving
runner:
  policy_hz: 2
  max_time_s: 40
  stuck_time_s: 20
output:
  plot: true
