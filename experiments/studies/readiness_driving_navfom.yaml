# Sim-to-real readiness of the car driven by the shipped multi-body NavFoM (navfom-multi, stage 7 of
# experiments/navfom_multi/recipe.yaml) from its six cameras on highway-env's 4-lane highway: the setup of
# readiness_driving.yaml with the model's own plans in place of the expert's, the ideal kinematic car beside the
# sedan profile reading its estimator. One factor at a time; the envelope is the largest level with SR >= 0.9 x
# nominal SR and tracking RMSE <= 1.0 m. Scene seeds start at 0, disjoint from the car's training seeds (3009+).
# Run: navlab study FILE [--quick].
study: readiness
name: readiness_driving_navfom
out: runs
thresholds:
  sr_fraction: 0.9
  track_rmse: 1.0
levels: null
base:
  seed: 0
  episodes: 20
  scene: {type: driving, scenario: highway, lanes: 4, vehicles: 30, duration: 30}
  controller: {type: lqr}
  policy: {type: navfom, checkpoint: navfom-multi, threads: 1}
  task: {type: driving}
  runner: {policy_hz: 2, max_time_s: 40, stuck_time_s: 20}
  output: {plot: false}
factors:
  latency:
    path: execution.latency_s
    levels: [0.0, 0.1, 0.2, 0.5]
    unit: s
    also: {execution.mode: async}
  control_rate:
    path: runner.control_hz
    levels: [10, 5, 2]
    unit: Hz
  actuator_lag:
    path: perturb.actuator.lag_s
    levels: [0.0, 0.1, 0.2, 0.4]
    unit: s
  odometry:
    path: [perturb.odometry.xy_per_m, perturb.odometry.yaw_per_m]
    levels: [0.0, 0.01, 0.02, 0.05]
    unit: m/sqrt(m) and rad/sqrt(m)
bodies:
  car:
    overrides: {robot: {type: car}}
  car_sedan:
    overrides: {robot: {type: car, profile: sedan}, estimation: {mode: estimator}}
quick:                    # --quick: 4 episodes a cell, 3 levels a factor
  levels: 3
  base:
    episodes: 4
