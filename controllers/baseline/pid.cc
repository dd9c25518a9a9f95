#include "controllers/baseline/pid.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace auvdive {

PidController::PidController(PidConfig config) : cfg_(std::move(config)) {
  const DiveModel& m = cfg_.model;
  const Matrix2 Bwq = m.B.topRows<2>() / m.Ts;
  if (std::abs(Bwq.determinant()) < 1e-12) {
    throw std::invalid_argument(
        "pid: the elevators cannot set heave and pitch independently "
        "(singular input matrix)");
  }
  alloc_ = Bwq.inverse();
  depth_rate_ = (m.A.row(kDepth) - Matrix4::Identity().row(kDepth)) / m.Ts;
}

ControlOutput PidController::step(const ControlInput& in) {
  const Vector2 ref = (*in.reference)(in.t);
  const Vector4& x = in.x_hat;
  const double Ts = cfg_.model.Ts;

  // depth loop (heave acceleration) and pitch loop (pitch acceleration)
  const double e_z = ref[0] - x[kDepth];
  const double z_rate = depth_rate_ * x;
  const double a_w = cfg_.depth_kp * e_z + cfg_.depth_ki * integral_ - cfg_.depth_kd * z_rate;
  const double a_q = cfg_.pitch_kp * (ref[1] - x[kPitch]) - cfg_.pitch_kd * x[kPitchRate];
  const Vector2 wanted = alloc_ * Vector2(a_w, a_q);

  // deflection and rate limits
  const Vector2 limit = cfg_.limits.deflection_limit();
  const double max_step = cfg_.limits.rate_limit * Ts;
  ControlOutput out;
  bool saturated = false;
  for (int i = 0; i < 2; ++i) {
    const double lo = std::max(-limit[i], in.u_prev[i] - max_step);
    const double hi = std::min(limit[i], in.u_prev[i] + max_step);
    out.u[i] = std::clamp(wanted[i], lo, hi);
    saturated |= out.u[i] != wanted[i];
  }

  // anti-windup: integrate only while the elevators follow the demand, or
  // when the error drives the integral back toward zero
  if (!saturated || e_z * integral_ < 0.0) {
    integral_ = std::clamp(integral_ + e_z * Ts, -cfg_.integral_limit, cfg_.integral_limit);
  }
  out.status = SolveStatus::kOptimal;
  return out;
}

}  // namespace auvdive
