# Cross-embodiment study of NavFoM's own predictions (lab.studies.cross_embodiment; run: navlab study FILE
# [--quick]). One episode of the shipped NavFoM (navfom-tiny, front camera) on the wheeled base, object goal in a
# 6 x 5 m studio, is recorded (its 8-waypoint plans, body frame); the SAME plans are then replayed by every body on
# an empty floor: plan k at the body's k-th planning tick (2 Hz), in its own body frame, metric. What it measures is
# whether the predictions NavFoM made for one body execute on the others (tracking, feasibility, limits), not
# whether they reach a goal. Scene seed 0 is disjoint from the training seeds (1000+).
study: cross_embodiment
name: cross_embodiment_navfom
out: runs
saturation: 0.95
record:
  file: null
  episode: 0
  experiment:
    name: cross_embodiment_navfom_source
    seed: 0
    scene: {type: indoor, rooms: 1, size: [6.0, 5.0], furniture_per_room: 4}
    robot: {type: wheeled, cameras: [{azimuth_deg: 0, height: 1.0, pitch_deg: -10, hfov_deg: 90}]}
    policy: {type: navfom, checkpoint: navfom-tiny}
    task: {type: object_goal, success_radius: 1.0, min_distance: 2.0}
    runner: {policy_hz: 2, max_time_s: 40}
base:
  seed: 0
  episodes: 1
  scene: {type: empty, size: 40.0}
  task: {type: point_goal, min_distance: 2.0, max_distance: 10.0}
  policy: {type: replay, scale: metric, on_end: finish}
  runner: {max_time_s: 90, stuck_time_s: 90}
  output: {plot: false}
bodies:
  wheeled: {robot: {type: wheeled}}
  quadruped_template: {robot: {type: quadruped}}
  quadruped_multibody: {robot: {type: quadruped, fidelity: multibody}}
  uav: {robot: {type: uav}, task.altitude: [1.5, 1.5]}
  car: {robot: {type: car}}
quick:                    # --quick: the multibody quadruped (about 1x real time) is left out
  run_bodies: [wheeled, quadruped_template, uav, car]
