// Lift and drag of an elevator plane from its effective angle of attack,
// valid for every angle and both flow directions.
//
//   gamma = atan2(w_r, u_r)      flow angle of the fin's velocity relative
//                                to the water (body frame, z down)
//   alpha = delta + gamma        wrapped to (-pi, pi]
//   CL = (1 - s) CLa alpha + s sin(2 alpha)
//   CD = CD0 + (1 - s) CL_lin^2 / (pi e AR) + s 2 sin^2(alpha)
//
// with s a smooth step from 0 at |alpha| = stall angle to 1 at stall angle
// + width: attached flow below stall, a flat plate above it and in reverse
// flow. Lift is perpendicular to the relative flow, drag opposes the fin's
// motion through the water (never a thrust).
#pragma once

#include "src/physics/vehicle_params.h"

namespace auvdive::physics {

struct FinForce {
  double X = 0, Z = 0;  // body frame (forward, down) [N]
  double alpha = 0;     // effective angle of attack [rad]
  double lift = 0;      // along the lift direction [N]
  double drag = 0;      // >= 0, against the relative flow [N]
};

double fin_lift_coefficient(const FinParams& f, double alpha);
double fin_drag_coefficient(const FinParams& f, double alpha);

// Force on a fin deflected by delta (leading edge up +) moving through the
// water with relative velocity (u_r, w_r) in the body frame.
FinForce fin_force(const FinParams& f, double delta, double u_r, double w_r, double rho);

}  // namespace auvdive::physics
