# Sim-to-real readiness study (lab.studies.readiness; run: navlab study FILE [--quick]).
# Per body, one factor at a time: latency (asynchronous execution), control rate, actuator lag, image noise,
# camera extrinsic error, mass/inertia mismatch, wind (UAV), ground friction (multibody quadruped), odometry
# drift. Each factor's first level is nominal. The report gives each body's readiness envelope: the largest
# level at which SR stays >= sr_fraction x nominal SR and the tracking RMSE stays under track_rmse.
# Policy: the expert (near 100 % SR nominally); `--set base.policy.type=navfom` swaps in NavFoM. Every plan is
# checked against the depth cameras' point cloud (metrics.predicted_collision).
study: readiness
name: sim2real_readiness
out: runs
thresholds:
  sr_fraction: 0.9        # SR must stay >= 0.9 x the body's nominal SR
  track_rmse: 0.10        # [m] mean tracking RMSE must stay under this
levels: null              # null: every level; N: N levels spread over each list (first and last kept)
base:
  seed: 0
  episodes: 20
  scene: {type: indoor, rooms: 3, size: [7.0, 5.0], furniture_per_room: 1}
  policy: {type: expert}
  task: {type: point_goal, min_distance: 2.5, max_distance: 6.0}
  runner: {max_time_s: 45}
  metrics: {predicted_collision: true}
  output: {plot: false}
factors:                  # name -> path(s), levels from nominal outwards, unit; `values` when the config wants
  latency:                # another form than the level; `also` is set on non-nominal levels; `bodies` restricts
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
  depth_noise:
    path: perturb.depth_noise_std
    levels: [0.0, 0.05, 0.1, 0.2]
    unit: m
  camera_extrinsic:
    path: perturb.camera.azimuth_deg
    levels: [0, 5, 10, 20]
    unit: deg azimuth
  mass:
    path: perturb.mass_scale
    levels: [1.0, 1.5, 2.0, 3.0]
    unit: x nominal
  wind:
    path: robot.wind.velocity
    levels: [0, 1, 2, 4]
    values: [[0, 0, 0], [1, 0, 0], [2, 0, 0], [4, 0, 0]]
    also: {robot.wind.drag: 0.1}
    unit: m/s (drag 0.1 N s/m)
    bodies: [uav, uav_crazyflie, uav_px4]
  friction:
    path: robot.multibody.friction
    levels: [0.8, 0.6, 0.4, 0.3]
    unit: Coulomb coefficient
    bodies: [quadruped_multibody, quadruped_a1]
  odometry:
    path: [perturb.odometry.xy_per_m, perturb.odometry.yaw_per_m]
    levels: [0.0, 0.01, 0.02, 0.05, 0.1]
    unit: m/sqrt(m) and rad/sqrt(m)
bodies:
  wheeled:
    overrides: {robot: {type: wheeled}}
  quadruped:
    overrides: {robot: {type: quadruped}}
    factors:              # the template has no mass: its velocity response time is the dynamics mismatch
      mass: {path: robot.tau_v, levels: [0.075, 0.15, 0.3, 0.6], unit: "s (tau_v; template has no mass)"}
  uav:
    overrides: {robot: {type: uav}, policy.spacing: 0.4, task.altitude: [1.0, 1.6]}
    factors:
      control_rate: {levels: [100, 50, 25, 10]}
  uav_crazyflie:          # hardware profile (docs/hardware.md): RotorPy's Crazyflie, motors, rotor drag; IMU + mocap
    overrides: {robot: {type: uav, profile: crazyflie}, estimation: {mode: estimator}, policy.spacing: 0.4,
                task.altitude: [1.0, 1.6]}
    factors:
      control_rate: {levels: [100, 50, 25, 10]}
      wind: {also: {robot.wind.drag: 0.004}, unit: "m/s (drag 0.004 N s/m: 0.1 scaled by the Crazyflie's mass)"}
  uav_px4:                # hardware profile: PX4 SIH's 1 kg quad-X, 50 ms motors; IMU + mocap
    overrides: {robot: {type: uav, profile: px4_quadx}, estimation: {mode: estimator}, policy.spacing: 0.4,
                task.altitude: [1.0, 1.6]}
    factors:
      control_rate: {levels: [100, 50, 25, 10]}
  wheeled_turtlebot3:     # hardware profile: TurtleBot3 Burger limits and motor curve; IMU, encoders, localisation
    overrides: {robot: {type: wheeled, profile: turtlebot3_burger}, estimation: {mode: estimator}}
  quadruped_multibody:    # about 1x real time: full size only
    overrides: {robot: {type: quadruped, fidelity: multibody}}
    factors:
      mass: {path: robot.multibody.mass_scale, levels: [1.0, 1.25, 1.5, 2.0]}
  quadruped_a1:           # hardware profile: the multibody A1 with Unitree's motor curve; IMU, odometry, localisation
    overrides: {robot: {type: quadruped, profile: a1}, estimation: {mode: estimator}}
    factors:
      mass: {path: robot.multibody.mass_scale, levels: [1.0, 1.25, 1.5, 2.0]}
quick:                    # --quick: 2 episodes, 3 levels per factor, short episodes, no multibody quadruped
  levels: 3
  run_bodies: [wheeled, quadruped, uav, uav_crazyflie, uav_px4, wheeled_turtlebot3]
  base:
    episodes: 2
    runner: {max_time_s: 30}
