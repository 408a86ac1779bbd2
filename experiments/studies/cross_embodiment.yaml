# Cross-embodiment study (lab.studies.cross_embodiment; run: navlab study FILE [--quick]).
# One episode of the expert on the wheeled base is recorded (its 8-waypoint plans, body frame), then the SAME
# plans are replayed by every body on an empty floor: plan k at the body's k-th planning tick (2 Hz), in its own
# body frame, metric (the metres as recorded; `--set base.policy.scale=alpha` rescales by alpha_task). The UAV
# holds its altitude (the plans' z is 0); the car times each plan through its 0.5 s waypoint instants.
study: cross_embodiment
name: cross_embodiment
out: runs
saturation: 0.95          # share of a limit that counts as "at the limit"
record:
  file: null              # an existing replay file (lab.policies.replay) instead of recording
  episode: 0
  experiment:
    name: cross_embodiment_source
    seed: 3
    scene: {type: indoor, rooms: 3, size: [8.0, 6.0], furniture_per_room: 1, seed: 11}
    robot: {type: wheeled}
    policy: {type: expert}
    task: {type: point_goal, min_distance: 5.0, max_distance: 9.0}
    runner: {max_time_s: 60}
base:
  seed: 0
  episodes: 1
  scene: {type: empty, size: 40.0}
  task: {type: point_goal, min_distance: 2.0, max_distance: 10.0}
  policy: {type: replay, scale: metric, on_end: finish}
  runner: {max_time_s: 90, stuck_time_s: 90}
  output: {plot: false}
bodies:                   # body name -> config overrides (dotted paths) of that body's cell
  wheeled: {robot: {type: wheeled}}
  quadruped_template: {robot: {type: quadruped}}
  quadruped_multibody: {robot: {type: quadruped, fidelity: multibody}}
  uav: {robot: {type: uav}, task.altitude: [1.5, 1.5]}
  car: {robot: {type: car}}
quick:                    # --quick: a shorter recording; the multibody quadruped (about 1x real time) is left out
  record:
    experiment:
      task: {min_distance: 3.0, max_distance: 5.0}
      runner: {max_time_s: 25}
  run_bodies: [wheeled, quadruped_template, uav, car]
