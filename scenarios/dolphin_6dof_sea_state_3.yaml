# The main job's set-up (scenarios/dolphin_sea_state_3.yaml) on the 6-DOF
# DOLPHIN Mk II (models/dolphin_mk2_6dof.xml): the same sea (sea state 3,
# 45 deg from a following sea), ROSO + PC-NMOL with the paper's 4-state
# model on the bow and stern planes, and a heading hold on the rudder
# (PID, controller.heading.*) keeping the course; the rudder has the
# elevators' limits (plant.rudder_limit_deg, plant.rudder_rate_limit_deg_s).
# Other headings: --set waves.encounter_angle_deg=0 (following), 90, 180 (head).
name: dolphin_6dof_sea_state_3
duration: 100
seed: 1
plant:
  type: mujoco
  model: models/dolphin_mk2_6dof.xml
  timestep: 0.001
  integrator: euler
  rudder_limit_deg: 30
  rudder_rate_limit_deg_s: 5
vehicle:
  speed: 1.832
controller:
  type: pc-nmol
  period: 0.1
  horizon: 30
  control_horizon: 2
  output_weight: 1
  input_weight: 10
  qp_solver: active-set
  linearization: paper
  # the physics is not the model: the controller keeps its predicted pitch
  # 1 deg inside the 5 deg bound (without it, 5.4 deg in calm water and
  # 5.9 deg in this sea)
  pitch_backoff_deg: 1
  heading:
    kp: 2
    ki: 0.05
    kd: 6
observer:
  type: roso
  gain: lmi
  lipschitz: 0.01
reference:
  depth: 3.5
  pitch_deg: 0
constraints:
  bow_limit_deg: 30
  stern_limit_deg: 25
  fin_rate_limit_deg_s: 5
  pitch_limit_deg: 5
  depth_min: 0
  depth_max: 5
initial:
  depth: 0
sensors:
  depth_noise_std: 0.01
  pitch_noise_std_deg: 0.1
waves:
  spectrum: pierson-moskowitz
  significant_height: 0.88
  peak_period: 7.5
  period_convention: peak
  encounter_angle_deg: 45
  components: 271
  drag_coefficient: 0.65
  inertia_coefficient: 1.95
  seed: 1
render:
  fps: 30
  width: 1280
  height: 720
  camera: profile
