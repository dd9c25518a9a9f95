# Model-mismatch robustness study: PC-NMOL, NPC and PID, all designed on the
# paper's model, flying the MuJoCo DOLPHIN Mk II in North Pacific sea state 3
# while the vehicle, the sea and the sensors are not what the model says.
#
#   auvdive sweep scenarios/mismatch_sweep.yaml --out renders/mismatch_sweep
#
# 3 controllers on a grid x 334 draws = 1002 runs of 100 s. All three
# controllers of one draw meet the same perturbed vehicle, sea and sensor
# noise (common random numbers), so their results compare pairwise. Each
# draw's sea and sensor-noise seeds come from the sweep seed.
#
# One controller alone: --set 'parameters.controller.type={grid: [npc]}'
name: mismatch_sweep
base: dolphin_sea_state_3.yaml
runs: 334
seed: 2017
parameters:
  controller.type: {grid: [pc-nmol, npc, pid]}

  # the vehicle: out of trim by what ballasting leaves (weight and buoyancy
  # each within 0.3 %, 86 N of the 28.5 kN; the centre of gravity within
  # 5 mm along and 1 cm up or down: 5 mm forward is a 140 N m bow-down
  # moment, the order of what the elevators can give back), added mass,
  # drag and lift as wrong as the empirical formulas are (10-20 %), fins
  # weaker, the surge speed away from the model's 1.832 m/s.
  # For scale, single runs of the base scenario: cg_x +2 cm, or added mass
  # -20 %, loses the vehicle (depth RMSE metres, pitch past 12 deg).
  perturb.mass: {normal: {mean: 1.0, std: 0.001, clip: [0.997, 1.003]}}
  perturb.buoyancy: {normal: {mean: 1.0, std: 0.001, clip: [0.997, 1.003]}}
  perturb.added_mass: {uniform: {min: 0.9, max: 1.1}}
  perturb.drag: {uniform: {min: 0.8, max: 1.2}}
  perturb.lift: {uniform: {min: 0.9, max: 1.1}}
  perturb.fin_area: {uniform: {min: 0.85, max: 1.05}}
  perturb.cg_x: {uniform: {min: -0.005, max: 0.005}}
  perturb.cg_z: {uniform: {min: -0.01, max: 0.01}}
  vehicle.speed: {uniform: {min: 1.6, max: 2.0}}
  # results must not depend on the machine's load (many runs share the cores)
  controller.npc.max_time: 0
  # the study's pitch bound is 10 deg, so the predictive controllers plan to
  # the true 5 deg bound rather than the main job's 1 deg tighter one (with
  # it they hold depth worse: README, The mismatch study)
  controller.pitch_backoff_deg: 0

  # sea state 3 (significant height 0.5-1.25 m, the paper's range), from
  # any heading between a following and a head sea
  waves.significant_height: {uniform: {min: 0.5, max: 1.25}}
  waves.encounter_angle_deg: {uniform: {min: 0, max: 180}}

  # sensors: depth and pitch noise, a measurement delay of 0-2 periods
  sensors.depth_noise_std: {uniform: {min: 0.0, max: 0.05}}
  sensors.pitch_noise_std_deg: {uniform: {min: 0.0, max: 0.5}}
  sensors.delay_steps: {choice: [0, 1, 2]}

pass:
  require_status_ok: true     # no physics or controller failure
  max_depth_violations: 0     # never broaches (depth > 0) nor passes 5 m
  max_depth_rmse_settled: 0.5 # depth held within 0.5 m RMS after 40 s (nominal: PID 0.19, PC-NMOL 0.25, NPC 0.21 m)
  max_abs_pitch_deg: 10
