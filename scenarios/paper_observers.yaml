# The paper's Fig. 2: ROSO and FOSO fed the same measurements and inputs in
# one run (the fair comparison), on the paper's Euler plant. PC-NMOL acts on
# the ROSO estimate; FOSO runs beside it on the same data. Both start from a
# wrong estimate of the unmeasured heave velocity and pitch rate, and the
# depth and pitch sensors are noisy.
name: paper_observers
duration: 100
seed: 3
plant:
  type: paper
controller:
  type: pc-nmol
  horizon: 30
  control_horizon: 2
  output_weight: 1
  input_weight: 10
observer:
  type: roso
  gain: lmi
  lipschitz: 0.01
  compare: true          # FOSO on the same measurements and inputs
  initial:
    heave_vel: 0.2       # the true initial state is at rest
    pitch_rate: -0.05
    depth: 0
    pitch_deg: 0
reference:
  depth: 3.5
  pitch_deg: 0
sensors:
  depth_noise_std: 0.01
  pitch_noise_std_deg: 0.05
