// Identification of the discrete diving model x(k+1) = A x(k) + B u(k) at
// Ts about straight and level flight of the MuJoCo vehicle in calm water:
// small-perturbation runs of one control period each, fitted by least
// squares, compared with the paper's model in its own state order
// (SNAME [w, q, z, theta]) and input order [bow, stern].
#pragma once

#include <cstdint>
#include <string>

#include "controllers/dive_model/dive_model.h"
#include "src/physics/mujoco_plant.h"
#include "src/physics/vehicle_params.h"

namespace auvdive::physics {

struct IdentifyOptions {
  std::string model_path;
  double speed = 1.832;  // surge speed held by the thruster [m/s]
  double depth = 3.5;    // depth of the operating point [m]
  double Ts = 0.1;       // sample period [s]
  double timestep = 0.001;
  MujocoIntegrator integrator = MujocoIntegrator::kEuler;
  int random_runs = 24;  // besides the 12 one-at-a-time +- runs
  std::uint64_t seed = 1;
  // Perturbation amplitudes: w [m/s], q [rad/s], z [m], theta [rad], fins [rad].
  double amp_w = 0.02, amp_q = 0.004, amp_z = 0.05, amp_theta = 0.01, amp_fin = 0.02;
  VehiclePerturbation perturb;  // applied to the loaded model
};

struct IdentifiedModel {
  Matrix4 A_flow;  // the one-period flow map's Jacobian (exact discretization)
  Matrix42 B_flow;
  Matrix4 Ac;        // continuous: log(A_flow) / Ts
  Matrix42 Bc;       // from B_flow = int_0^Ts e^{Ac s} ds Bc
  Matrix4 A_euler;   // I + Ts Ac, comparable with the paper's printed A
  Matrix42 B_euler;  // Ts Bc
  Vector4 drift;     // x(k+1) - x(k) at the operating point (not an equilibrium if nonzero)
  double fit_residual_rms = 0;  // of the least-squares fit, per state entry
  int runs = 0;
};

// Throws std::invalid_argument when the model does not load, and
// std::runtime_error when a run fails. On a 6-DOF model the lateral motion
// stays zero (rudder held at zero) and this is its vertical plane.
IdentifiedModel identify_dive_model(const IdentifyOptions& opt);

// The 6-DOF model's lateral plane about the same operating point, fitted
// the same way: x = [v, p, r, phi] (SNAME sway velocity, roll rate, yaw
// rate, roll), u = rudder (rad, positive turns the nose to starboard).
// Amplitudes: v opt.amp_w, p 0.01 rad/s, r opt.amp_q, phi opt.amp_theta,
// rudder opt.amp_fin.
struct IdentifiedLateral {
  Matrix4 Ac;             // continuous, log(A_flow) / Ts
  Eigen::Vector4d Bc;     // continuous
  Eigen::Vector4d drift;  // x(k+1) - x(k) at the operating point
  double fit_residual_rms = 0;
  int runs = 0;
};
// Throws std::invalid_argument when the model does not load or is not a
// 6-DOF model, std::runtime_error when a run fails.
IdentifiedLateral identify_lateral_model(const IdentifyOptions& opt);

// |identified - paper| / |paper| entrywise where |paper| >= threshold,
// NaN elsewhere.
Eigen::MatrixXd relative_errors(const Eigen::MatrixXd& identified, const Eigen::MatrixXd& paper,
                                double threshold = 0.05);

}  // namespace auvdive::physics
