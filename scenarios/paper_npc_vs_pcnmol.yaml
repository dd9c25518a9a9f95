# The paper's Fig. 4/5 comparison (Sec. 3): NPC (nonlinear prediction,
# SLSQP) against PC-NMOL (online linearization, one QP) on the paper's
# Euler plant, from rest at the surface to 3.5 m, every constraint of the
# paper, full state feedback (observer: truth) as the paper assumed for
# Fig. 4/5, in the paper's sea (sea state 3: Pierson-Moskowitz, Hs 0.88 m,
# peak period 7.5 s, 45 deg, 271 components, Cd 0.65, Cm 1.95) with the
# wave load entering through the printed D (waves.load_mapping: paper,
# load_scale 1), the paper's own disturbance scaling of its Euler plant.
#
# This file is the NPC run; the PC-NMOL run is the same file with one key
# changed, so the two share every setting but the prediction model:
#
#   auvdive run scenarios/paper_npc_vs_pcnmol.yaml --out renders/npc
#   auvdive run scenarios/paper_npc_vs_pcnmol.yaml --set controller.type=pc-nmol --out renders/pcnmol
#   auvdive compare renders/npc renders/pcnmol --out renders/npc_vs_pcnmol
#
# Calm water: add --set waves.spectrum=none to both runs.
#
# NPC's limits: at most 50 cost evaluations per SLSQP program and no
# wall-clock limit (max_time: 0), so that the evaluation cap is the limit
# that binds and log.csv is the same on every machine (a non-zero max_time
# marks the run not reproducible).
name: paper_npc_vs_pcnmol
duration: 100
seed: 1
plant:
  type: paper
vehicle:
  speed: 1.832
controller:
  type: npc
  period: 0.1
  horizon: 30          # Np
  control_horizon: 2   # Nu
  output_weight: 1     # Q = I
  input_weight: 10     # R = 10 I
  soft_penalty: 10000  # exact L1 penalty on output-bound violations (both controllers)
  prediction_model: paper
  qp_solver: active-set  # PC-NMOL only
  linearization: paper   # PC-NMOL only
  npc:
    max_iterations: 50
    max_time: 0
    tolerance: 1.0e-6
    force_failure: false
observer:
  type: truth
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
  load_mapping: paper
  load_scale: 1
