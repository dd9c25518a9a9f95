#include "src/physics/fin_lift.h"

#include <cmath>

namespace auvdive::physics {
namespace {

// 0 below a, 1 above b, C1 smoothstep between.
double smooth_step(double x, double a, double b) {
  if (x <= a) return 0.0;
  if (x >= b) return 1.0;
  const double s = (x - a) / (b - a);
  return s * s * (3.0 - 2.0 * s);
}

double stall_blend(const FinParams& f, double alpha) {
  return smooth_step(std::abs(alpha), f.stall_angle, f.stall_angle + f.stall_width);
}

}  // namespace

double fin_lift_coefficient(const FinParams& f, double alpha) {
  const double s = stall_blend(f, alpha);
  return (1.0 - s) * f.lift_slope * alpha + s * std::sin(2.0 * alpha);
}

double fin_drag_coefficient(const FinParams& f, double alpha) {
  const double s = stall_blend(f, alpha);
  const double cl_lin = f.lift_slope * alpha;
  const double induced = cl_lin * cl_lin / (M_PI * f.efficiency * f.aspect_ratio);
  const double sa = std::sin(alpha);
  return f.cd0 + (1.0 - s) * induced + s * 2.0 * sa * sa;
}

FinForce fin_force(const FinParams& f, double delta, double u_r, double w_r, double rho) {
  FinForce out;
  const double v2 = u_r * u_r + w_r * w_r;
  if (v2 <= 0.0 || f.area <= 0.0) return out;
  const double gamma = std::atan2(w_r, u_r);
  out.alpha = std::remainder(delta + gamma, 2.0 * M_PI);
  const double qS = 0.5 * rho * v2 * f.area;
  out.lift = qS * fin_lift_coefficient(f, out.alpha);
  out.drag = qS * fin_drag_coefficient(f, out.alpha);
  // Lift along (sin gamma, -cos gamma), drag along -(cos gamma, sin gamma).
  const double inv_v = 1.0 / std::sqrt(v2);
  const double cg = u_r * inv_v, sg = w_r * inv_v;
  out.X = out.lift * sg - out.drag * cg;
  out.Z = -out.lift * cg - out.drag * sg;
  return out;
}

}  // namespace auvdive::physics
