# The main job: the MuJoCo DOLPHIN Mk II in the paper's sea (sea state 3:
# Pierson-Moskowitz, Hs 0.88 m, peak period 7.5 s, 45 deg from a following
# sea, 271 components), ROSO + PC-NMOL with the paper's model and weights,
# 100 s from the surface to 3.5 m, every constraint of the paper.
name: dolphin_sea_state_3
duration: 100
seed: 1
plant:
  type: mujoco
  model: models/dolphin_mk2.xml
  timestep: 0.001
  integrator: euler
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
