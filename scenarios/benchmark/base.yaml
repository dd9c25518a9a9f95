# The base scenario of `auvdive benchmark` (src/sim/benchmark.h): the
# MuJoCo DOLPHIN Mk II of the main job with ROSO and the paper's model,
# weights and constraints. The benchmark sets, per run, the controller
# (its --controllers entry), the sea state (waves.significant_height,
# waves.peak_period), the heading (waves.encounter_angle_deg), the depth
# (reference.depth = initial.depth, constraints.depth_min/max), duration,
# metrics.steady_start and the seeds. Changing this file changes the
# suite: a results directory of the old one is then not resumed.
name: benchmark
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
  pitch_backoff_deg: 1
  npc:
    max_time: 0
observer:
  type: roso
  gain: lmi
  lipschitz: 0.01
reference:
  pitch_deg: 0
constraints:
  bow_limit_deg: 30
  stern_limit_deg: 25
  fin_rate_limit_deg_s: 5
  pitch_limit_deg: 5
sensors:
  depth_noise_std: 0.01
  pitch_noise_std_deg: 0.1
waves:
  spectrum: pierson-moskowitz
  period_convention: peak
  components: 271
  drag_coefficient: 0.65
  inertia_coefficient: 1.95
