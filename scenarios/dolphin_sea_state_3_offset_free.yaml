# The main job's dive and sea (dolphin_sea_state_3.yaml: the MuJoCo DOLPHIN
# Mk II, the paper's sea state 3 at 45 deg, ROSO + PC-NMOL with the paper's
# model and weights) with PC-NMOL made offset-free: an augmented Kalman
# observer estimates the wave load as a heave and pitch acceleration (a
# bias plus a damped resonator at the sea's peak encounter frequency) and
# the prediction runs that model forward over the horizon
# (controllers/mpc/offset_free_pc_nmol.h).
name: dolphin_sea_state_3_offset_free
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
  # the forecast wave load is beyond what the elevators can give back
  # (README), so the predicted pitch often breaks its bound whatever the
  # plan: a softer penalty on that keeps the plan tracking (with the
  # default 1e4 the depth RMSE after 40 s is 0.52 m, with 100 0.27 m)
  soft_penalty: 100
  disturbance:
    model: wave
    # 0.838 rad/s (peak period 7.5 s) met 45 deg off a following sea at
    # 1.832 m/s: 0.838 - 0.838^2 * 1.832 * cos(45 deg) / 9.81
    frequency: 0.745
    damping: 0.1
    state_noise: 0.001
    bias_noise: 0.001
    wave_noise: 0.02
    depth_noise: 0.01
    pitch_noise_deg: 0.1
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
