# A small sweep on the paper plant for the tests: two controllers on a grid,
# three draws each of sensor noise, delay and waves, 20 s runs.
name: paper_sweep
base: ../../scenarios/paper_depth_keeping.yaml
runs: 3
seed: 11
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
  # 20 s runs are still diving at 10 s: PC-NMOL passes (0.9 m), PID fails
  # (1.1 m), so both verdicts are exercised
  max_depth_rmse_settled: 1.0
