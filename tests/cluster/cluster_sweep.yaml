# The sweep that README's cluster lines run in tests/cluster: PID and
# PC-NMOL on a grid, 8 draws of sensor noise, delay and waves, 20 s runs of
# the paper plant: 16 runs, 4 in each of 4 shards.
name: cluster_sweep
base: ../../scenarios/paper_depth_keeping.yaml
runs: 8
seed: 19
parameters:
  duration: 20
  metrics.steady_start: 10
  controller.type: {grid: [pid, pc-nmol]}
  sensors.depth_noise_std: {uniform: {min: 0.0, max: 0.02}}
  sensors.delay_steps: {choice: [0, 1]}
  waves.spectrum: pierson-moskowitz
  waves.load_scale: {uniform: {min: 0.0, max: 0.05}}
  waves.encounter_angle_deg: {uniform: {min: 0, max: 180}}
pass:
  require_status_ok: true
  max_abs_pitch_deg: 5
  max_depth_rmse_settled: 1.0
