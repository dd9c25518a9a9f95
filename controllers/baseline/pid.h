// The PID baseline: a depth loop and a pitch loop, each asking for an
// acceleration (heave and pitch), allocated to the two elevators through
// the model's input matrix, with the deflection and rate limits applied
// and conditional-integration anti-windup on the depth integral.
//
//   a_w = kp_z e_z + ki_z int(e_z) - kd_z dz/dt      e_z = z_ref - z
//   a_q = kp_t (theta_ref - theta) - kd_t q
//   [bow, stern] = Bc_wq^-1 [a_w, a_q]               Bc_wq = rows w, q of B / Ts
#pragma once

#include "controllers/interfaces.h"

namespace auvdive {

struct PidConfig {
  DiveModel model;  // for the allocation (B) and the depth rate (row z of A)
  ActuatorLimits limits;
  double depth_kp = 0.2;
  double depth_ki = 0.002;
  double depth_kd = 0.4;
  double pitch_kp = 0.5;
  double pitch_kd = 1.2;
  double integral_limit = 2.0;  // [m s]
};

class PidController final : public Controller {
 public:
  explicit PidController(PidConfig config);
  std::string name() const override { return "pid"; }
  void reset() override { integral_ = 0.0; }
  ControlOutput step(const ControlInput& in) override;

 private:
  PidConfig cfg_;
  Matrix2 alloc_;                  // inverse of the elevators' [heave; pitch] accelerations per rad
  Eigen::RowVector4d depth_rate_;  // dz/dt = depth_rate_ x
  double integral_ = 0.0;
};

}  // namespace auvdive
