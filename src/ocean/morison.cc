// Morison strip loads on a slender hull in waves.
#include "src/ocean/morison.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

namespace auvdive::ocean {

HullStrips make_hull_strips(double length, double diameter, int n, double nose_fraction,
                            double tail_fraction) {
  if (!(length > 0.0) || !std::isfinite(length) || !(diameter > 0.0) || !std::isfinite(diameter)) {
    throw std::invalid_argument("make_hull_strips: length and diameter must be finite and > 0");
  }
  if (n < 1) throw std::invalid_argument("make_hull_strips: need at least one strip");
  if (!(nose_fraction >= 0.0) || !(tail_fraction >= 0.0) ||
      !(nose_fraction + tail_fraction <= 1.0)) {
    throw std::invalid_argument(
        "make_hull_strips: nose and tail fractions must be >= 0 and sum to at most 1");
  }
  HullStrips s;
  const double dx = length / n;
  const double nose = nose_fraction * length, tail = tail_fraction * length;
  for (int j = 0; j < n; ++j) {
    // stations from the tail (x = -L/2) forward, at the strip centres
    const double x = -0.5 * length + (j + 0.5) * dx;
    const double from_nose = 0.5 * length - x;
    const double from_tail = x + 0.5 * length;
    double d = diameter;
    if (nose > 0.0 && from_nose < nose) {
      const double e = 1.0 - from_nose / nose;  // elliptic nose
      d = diameter * std::sqrt(std::max(0.0, 1.0 - e * e));
    } else if (tail > 0.0 && from_tail < tail) {
      d = diameter * from_tail / tail;  // conical tail
    }
    s.x.push_back(x);
    s.diameter.push_back(d);
    s.dx.push_back(dx);
  }
  return s;
}

double morison_strip_force(double diameter, double dx, double w_rel, double dw_fluid,
                           const MorisonCoefficients& c, double rho) {
  const double area = 0.25 * M_PI * diameter * diameter;
  const double inertia = rho * c.inertia * area * dw_fluid;
  const double drag = 0.5 * rho * c.drag * diameter * w_rel * std::abs(w_rel);
  return (inertia + drag) * dx;
}

double axial_wave_inertia_force(double diameter, double dx, double du_axial, double ca_axial,
                                double rho) {
  const double area = 0.25 * M_PI * diameter * diameter;
  return rho * (1.0 + ca_axial) * area * dx * du_axial;
}

double submerged_fraction(double depth_below_surface, double radius) {
  if (!(radius > 0.0)) return depth_below_surface > 0.0 ? 1.0 : 0.0;
  const double h = depth_below_surface / radius;
  if (h >= 1.0) return 1.0;
  if (h <= -1.0) return 0.0;
  // the segment below the surface subtends alpha = 2 acos(-h)
  const double alpha = 2.0 * std::acos(-h);
  return (alpha - std::sin(alpha)) / (2.0 * M_PI);
}

namespace {

// The load with or without the waves' kinematics.
HullLoad strip_sum(const WaveField* waves, const HullStrips& strips, const MorisonCoefficients& c,
                   const HullMotion& m, double t) {
  const std::size_t n = strips.x.size();
  if (strips.diameter.size() != n || strips.dx.size() != n) {
    throw std::invalid_argument("morison_hull_load: strips x, diameter and dx differ in length (" +
                                std::to_string(n) + ", " + std::to_string(strips.diameter.size()) +
                                ", " + std::to_string(strips.dx.size()) + ")");
  }
  thread_local std::vector<double> xe, de;
  thread_local std::vector<PointKinematics> kin;
  xe.resize(n);
  de.resize(n);
  kin.assign(n, PointKinematics{});
  const double cp = std::cos(m.pitch), sp = std::sin(m.pitch);
  // The strips' earth positions and the water's motion there.
  for (std::size_t j = 0; j < n; ++j) {
    xe[j] = m.x + strips.x[j] * cp;
    de[j] = m.depth - strips.x[j] * sp;
  }
  if (waves && !waves->is_calm()) {
    waves->kinematics(t, xe.data(), nullptr, de.data(), static_cast<int>(n), kin.data());
  }
  // Each strip's force along the body's z axis, on its wetted part;
  // M = -sum x dZ.
  HullLoad load;
  for (std::size_t j = 0; j < n; ++j) {
    const double w_fluid = kin[j].u * sp + kin[j].w * cp;
    const double dw_fluid = kin[j].du * sp + kin[j].dw * cp;
    const double w_body = m.w - strips.x[j] * m.q;
    const double wetted = submerged_fraction(de[j] + kin[j].eta, 0.5 * strips.diameter[j]);
    const double dz = wetted * morison_strip_force(strips.diameter[j], strips.dx[j],
                                                   w_fluid - w_body, dw_fluid, c);
    load.heave_force += dz;
    load.pitch_moment -= strips.x[j] * dz;
  }
  return load;
}

}  // namespace

HullLoad morison_hull_load(const WaveField& waves, const HullStrips& strips,
                           const MorisonCoefficients& c, const HullMotion& m, double t) {
  return strip_sum(&waves, strips, c, m, t);
}

HullLoad morison_wave_load(const WaveField& waves, const HullStrips& strips,
                           const MorisonCoefficients& c, const HullMotion& m, double t) {
  const HullLoad total = strip_sum(&waves, strips, c, m, t);
  const HullLoad still = strip_sum(nullptr, strips, c, m, t);
  return {total.heave_force - still.heave_force, total.pitch_moment - still.pitch_moment};
}

}  // namespace auvdive::ocean
