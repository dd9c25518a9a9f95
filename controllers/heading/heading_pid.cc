#include "controllers/heading/heading_pid.h"

#include <algorithm>
#include <cmath>

namespace auvdive {

double wrapped_heading_error(double psi, double psi_ref) {
  double e = std::remainder(psi - psi_ref, 2.0 * M_PI);  // [-pi, pi]
  if (e <= -M_PI) e += 2.0 * M_PI;
  return e;
}

double HeadingPid::command(double e, double r, double dt) {
  const double unclamped = -(cfg_.kp * e + cfg_.ki * integral_ + cfg_.kd * r);
  const double u = std::clamp(unclamped, -cfg_.limit, cfg_.limit);
  // Integrate only while the rudder is not saturated (or the error unwinds it).
  if (u == unclamped || (unclamped > cfg_.limit) == (e > 0)) {
    integral_ = std::clamp(integral_ + e * dt, -cfg_.integral_limit, cfg_.integral_limit);
  }
  return u;
}

}  // namespace auvdive
