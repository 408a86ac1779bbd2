# Sim-to-real readiness of the shipped NavFoM (navfom-tiny) on the task it was trained for: object goal in a
# 6 x 5 m studio, one front camera (1.0 m, -10 deg pitch, 90 deg HFoV). Its own predictions drive each body:
# the ideal wheeled base, the TurtleBot3 Burger profile reading its estimator, the quadruped template, and the
# A1, Crazyflie and PX4 profiles (full size, or --quick --set 'quick.run_bodies=[quadruped_a1]' and so on).
# One factor at a time; the envelope is the largest level with SR >= 0.9 x the body's nominal SR and tracking
# RMSE <= 0.10 m. NavFoM reads pixels, so image noise and camera error reach the policy itself here.
# Scene seeds start at 0, disjoint from the training seeds (1000+). Run: navlab study FILE [--quick].
study: readiness
name: readiness_navfom
out: runs
thresholds:
  sr_fraction: 0.9
  track_rmse: 0.10
levels: null
base:
  seed: 0
  episodes: 30
  scene: {type: indoor, rooms: 1, size: [6.0, 5.0], furniture_per_room: 4}
  policy: {type: navfom, checkpoint: navfom-tiny}
  task: {type: object_goal, success_radius: 1.0, min_distance: 2.0}
  runner: {policy_hz: 2, max_time_s: 40}
  metrics: {predicted_collision: true}
  output: {plot: false}
factors:
  latency:
    path: execution.latency_s
    levels: [0.0, 0.1, 0.2, 0.3, 0.5]
    unit: s
    also: {execution.mode: async}
  control_rate:
    path: runner.control_hz
    levels: [50, 25, 10, 5]
    unit: Hz
  actuator_lag:
    path: perturb.actuator.lag_s
    levels: [0.0, 0.05, 0.1, 0.2, 0.4]
    unit: s
  image_noise:
    path: [perturb.image_noise_std]
    levels: [0, 10, 25, 50]
    unit: "intensity std (0-255)"
  camera_extrinsic:
    path: perturb.camera.azimuth_deg
    levels: [0, 5, 10, 20]
    unit: deg azimuth
  mass:
    path: perturb.mass_scale
    levels: [1.0, 1.5, 2.0, 3.0]
    unit: x nominal
  odometry:
    path: [perturb.odometry.xy_per_m, perturb.odometry.yaw_per_m]
    levels: [0.0, 0.01, 0.02, 0.05, 0.1]
    unit: m/sqrt(m) and rad/sqrt(m)
bodies:                   # &front: the one front camera navfom-tiny was trained with
  wheeled:
    overrides: {robot: {type: wheeled, cameras: &front [{azimuth_deg: 0, height: 1.0, pitch_deg: -10, hfov_deg: 90}]}}
  wheeled_turtlebot3:
    overrides: {robot: {type: wheeled, profile: turtlebot3_burger, cameras: *front}, estimation: {mode: estimator}}
  quadruped:
    overrides: {robot: {type: quadruped, cameras: *front}}
    factors:
      mass: {path: robot.tau_v, levels: [0.075, 0.15, 0.3, 0.6], unit: "s (tau_v; template has no mass)"}
  quadruped_a1:           # the multibody A1 with its motor curve, reading its estimator (1-2x real time)
    overrides: {robot: {type: quadruped, profile: a1, cameras: *front}, estimation: {mode: estimator}}
    factors:
      mass: {path: robot.multibody.mass_scale, levels: [1.0, 1.25, 1.5, 2.0]}
  uav_crazyflie:          # the UAV profiles with the training rig (the UAV's default camera); IMU + mocap
    overrides: {robot: {type: uav, profile: crazyflie}, controller: {type: se3}, estimation: {mode: estimator}}
  uav_px4:
    overrides: {robot: {type: uav, profile: px4_quadx}, controller: {type: se3}, estimation: {mode: estimator}}
quick:                    # --quick: 10 episodes a cell, 3 levels a factor, the ground bodies (UAVs: run_bodies)
  levels: 3
  run_bodies: [wheeled, wheeled_turtlebot3, quadruped]
  base:
    episodes: 10
