# Your own controller: the paper's Sec. 3 set-up (the Euler model of
# DOLPHIN Mk II, from rest at the surface to 3.5 m, every constraint on)
# flown by the C plugin examples/plugins/pd_depth.c, a PD depth and pitch
# loop allocated through the paper's input matrix. Build the plugin, then
#
#   cmake --build build --target auvdive auvdive_pd
#   build/auvdive run scenarios/plugin_pd.yaml
#
# The path is tried against this file's directory, then the directory
# above it (the source tree, as plant.model), so this finds the library of
# the README's build directory `build`; another build directory:
#   --set controller.plugin.path=/path/to/build/examples/plugins/libauvdive_pd.so
name: plugin_pd
duration: 100
seed: 1
plant:
  type: paper
vehicle:
  speed: 1.832
controller:
  type: plugin
  period: 0.1
  plugin:
    path: build/examples/plugins/libauvdive_pd.so
    config:            # handed to the plugin's create as JSON; these are its defaults
      depth_kp: 0.2
      depth_kd: 0.4
      pitch_kp: 0.5
      pitch_kd: 1.2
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
