#include "src/physics/buoyancy.h"

#include <algorithm>
#include <cmath>

namespace auvdive::physics {

CircleSubmergence submerged_circle(double radius, double h) {
  CircleSubmergence s;
  const double full = M_PI * radius * radius;
  if (h >= radius) {
    s.area = full;
    s.fraction = 1.0;
    return s;
  }
  if (h <= -radius) return s;
  // Central angle of the wetted arc; the segment lies below the chord.
  const double a = 2.0 * std::acos(std::clamp(-h / radius, -1.0, 1.0));
  const double seg = a - std::sin(a);
  s.area = 0.5 * radius * radius * seg;
  s.fraction = s.area / full;
  // Centroid of a circular segment, 4 r sin^3(a/2) / (3 (a - sin a)),
  // measured from the centre toward the segment (down).
  const double sh = std::sin(0.5 * a);
  s.centroid = seg > 1e-12 ? 4.0 * radius * sh * sh * sh / (3.0 * seg) : radius;
  return s;
}

double smooth_unit_clamp(double x, double eps) {
  // ramp(x) = max(x, 0) with its corner rounded over [-eps, eps].
  auto ramp = [eps](double v) {
    if (v <= -eps) return 0.0;
    if (v >= eps) return v;
    return (v + eps) * (v + eps) / (4.0 * eps);
  };
  return ramp(x) - ramp(x - 1.0);
}

StrutSubmergence submerged_strut(double length, double h_base, double cos_pitch, double eps) {
  StrutSubmergence s;
  const double rise = length * std::max(cos_pitch, 1e-6);
  s.length = length * smooth_unit_clamp(h_base / rise, eps / length);
  return s;
}

}  // namespace auvdive::physics
