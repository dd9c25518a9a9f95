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
  # 4.5 s: with the paper's 3 s the plan sees less than half a wave
  # period ahead (sea state 3 at 45 deg, 5 seeds: 0.182 m against 0.203 m
  # at 3 s, and 2 s loses depth)
  horizon: 45
  control_horizon: 2
  output_weight: 1
  input_weight: 10
  qp_solver: active-set
  linearization: paper
  # the physics is not the model: the controller keeps its predicted pitch
  # 1 deg inside the 5 deg bound (without it, 5.4 deg in calm water and
  # 5.9 deg in this sea)
  pitch_backoff_deg: 1
  disturbance:
    model: wave
    # near the heave load's spectral centroid in encounter: the load is
    # the fluid's acceleration (omega^2 times the elevation), so it sits
    # near 1.0 rad/s (this run's wave_heave_force after 20 s, seeds 1-5:
    # 0.99-1.05), above the sea's 0.745 rad/s peak met 45 deg off a
    # following sea at 1.832 m/s; 1.1 held depth best of 0.9-1.2 on the
    # benchmark's sea state 3 at 45 deg
    frequency: 1.1
    damping: 0.1
    state_noise: 0.001
    # a bias that follows in seconds: the dive from the surface and the
    # out-of-trim vehicles of the mismatch study load it with what the
    # model does not know, and a slow one (0.001) then winds up into a
    # depth swing of metres (0.02 with the 1.5 s forecast below: mismatch
    # study 268 passes of 334, 0.01: 263, 0.005: 228)
    bias_noise: 0.02
    wave_noise: 0.3
    # the pitch load, as an acceleration, is about 8 times smaller than
    # the heave one
    pitch_channel_scale: 0.125
    # the forecast is used over the first 1.5 s of the horizon (zero
    # beyond it), about a quarter period of the 1.1 rad/s resonator: run
    # over the whole 4.5 s, the load the dive from the surface or an
    # out-of-trim vehicle puts in the estimate (and a resonator off the
    # sea's true encounter frequency, 0-180 deg in the mismatch study)
    # drives the plan into 10-12 deg of pitch (README, Offset-free PC-NMOL)
    forecast_time: 1.5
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
