# Object-goal navigation with the Unitree A1 at full fidelity: Drake's MultibodyPlant (SAP contact, implicit
# PD joints, URDF torque limits) walked by the trot controller of controllers/legged/locomotion.py, under the
# same 50 Hz twist tracker as the template. About 1x real time on 2 cores: a handful of episodes, not sweeps
# (sweeps use quadruped_objectnav.yaml's template, fitted to this model: `navlab bench template-fit`).
name: quadruped_multibody
seed: 0
episodes: 3
scene:
  type: indoor
  rooms: 4
  size: [10.0, 8.0]
robot:
  type: quadruped
  fidelity: multibody
controller:
  type: twist_tracker
  rate_hz: 50
policy:
  type: expert
task:
  type: object_goal
  success_radius: 1.0
runner:
  policy_hz: 2
  max_time_s: 90
