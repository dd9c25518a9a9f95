# The paper's Sec. 3 set-up: the Euler model of DOLPHIN Mk II as the plant,
# from rest at the surface to 3.5 m in 100 s, every constraint on.
name: paper_depth_keeping
duration: 100
seed: 1
plant:
  type: paper
vehicle:
  speed: 1.832
controller:
  type: pc-nmol
  period: 0.1
  horizon: 30          # Np
  control_horizon: 2   # Nu
  output_weight: 1     # Q = I
  input_weight: 10     # R = 10 I
  qp_solver: active-set
  linearization: paper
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
  pitch_deg: 0
  heave_vel: 0
  pitch_rate: 0
sensors:
  depth_noise_std: 0
  pitch_noise_std_deg: 0
