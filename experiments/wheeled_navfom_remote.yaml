# NavFoM served over HTTP, as the paper deploys it. Start the server first, with a token of your own:
#   export NAVLAB_TOKEN=$(python -c 'import secrets; print(secrets.token_urlsafe(32))')
#   navlab serve --preset tiny --port 8000          (or --checkpoint DIR for a trained model)
# then `navlab run experiments/wheeled_navfom_remote.yaml` in a shell with the same NAVLAB_TOKEN.
# Planning is asynchronous: the robot keeps tracking its current plan while the next one is computed from an
# observation `execution.latency_s` old (simulated time; the paper's server answers within 0.5 s), and each
# plan takes over when it arrives, re-timed from the robot's state then. Delete policy.url to have the lab
# serve the model itself on loopback, in this process.
name: wheeled_navfom_remote
seed: 0
episodes: 2
scene:
  type: indoor
  rooms: 3
robot:
  type: wheeled
  cameras:
    - {azimuth_deg: 0, height: 0.6, pitch_deg: -10}
    - {azimuth_deg: 90, height: 0.6, pitch_deg: -10}
    - {azimuth_deg: 180, height: 0.6, pitch_deg: -10}
    - {azimuth_deg: 270, height: 0.6, pitch_deg: -10}
policy:
  type: remote
  url: http://127.0.0.1:8000
  token_env: NAVLAB_TOKEN
  timeout_s: 10
  retries: 3
  encoding: jpeg
  jpeg_quality: 90
execution:
  mode: async
  latency_s: 0.3
  jitter_s: 0.1
  loss: 0.0
task:
  type: object_goal
runner:
  max_time_s: 20
