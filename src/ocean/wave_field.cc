// One seeded irregular sea: discretization of the spectrum into components
// and deep-water linear kinematics, vectorized over components.
//
// Phase of component i at earth (x, y) and time t:
//   psi_i = omega_i t - k_i (x cos(heading) + y sin(heading)) + phi_i
// and with d the depth (down +), SNAME vertical (down +):
//   eta = sum a cos psi                       (elevation, up +)
//   u_h = sum a omega e^{-kd} cos psi         (along the travel direction)
//   w   = sum a omega e^{-kd} sin psi         (down +: d eta/dt = -w at d = 0)
//   du_h = -sum a omega^2 e^{-kd} sin psi,    dw = sum a omega^2 e^{-kd} cos psi
// and u = cos(heading) u_h on the course.
#include "src/ocean/wave_field.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

#include "src/ocean/morison.h"
#include "src/ocean/phasor_kernels.h"

// The kernels pass vectors by value only between inlined functions.
#pragma GCC diagnostic ignored "-Wpsabi"

namespace auvdive::ocean {
namespace {

using kernels::hsum;
using kernels::kLanes;
using kernels::load;
using kernels::splat;
using kernels::store;
using kernels::Sums;
using kernels::Vd;

// The components as padded arrays, for the kernels.
struct Components {
  const double* omega;
  const double* k;
  const double* amp;
  const double* phase;
  const double* kx;
  const double* ky;
  int n;  // a multiple of kLanes
};

// A [0, 1) uniform from one 64-bit draw: the top 53 bits.
double unit_uniform(std::uint64_t bits) {
  return static_cast<double>(bits >> 11) * 0x1.0p-53;
}

// Per-call scratch, one per thread so that a shared WaveField stays safe.
double* scratch(std::size_t n) {
  thread_local std::vector<double> buffer;
  if (buffer.size() < n) buffer.resize(n);
  return buffer.data();
}

// The kernels may fuse multiplies and adds (FMA where the clone has it).
#pragma GCC push_options
#pragma GCC optimize("fp-contract=fast")

// Arbitrary points: one complex exponential per component and point.
AUVDIVE_OCEAN_CLONES
void kinematics_at_points(const Components& c, double t, const double* x, const double* y,
                          const double* depth, int n, double cos_heading, double sin_heading,
                          PointKinematics* out) {
  for (int p = 0; p < n; ++p) {
    const double xp = x ? x[p] : 0.0, yp = y ? y[p] : 0.0;
    const double dp = depth ? std::max(depth[p], 0.0) : 0.0;
    Sums sum;
    for (int i = 0; i < c.n; i += kLanes) {
      const Vd om = load(c.omega + i);
      const Vd psi = (om * t + load(c.phase + i)) - (load(c.kx + i) * xp + load(c.ky + i) * yp);
      Vd cs, sn;
      kernels::sincos4(psi, &cs, &sn);
      const Vd a = load(c.amp + i);
      const Vd d = om * kernels::exp4(load(c.k + i) * -dp);
      sum.add(a * cs, a * sn, d, om);
    }
    out[p] = sum.result(cos_heading, sin_heading);
  }
}

// Equally spaced points on a line: phasors advanced from point to point.
AUVDIVE_OCEAN_CLONES
void kinematics_along_line(const Components& c, double t, double x0, double y0, double d0,
                           double sx, double sy, double sd, int n, double cos_heading,
                           double sin_heading, PointKinematics* out) {
  double* qr = scratch(6 * static_cast<std::size_t>(c.n));
  double* qi = qr + c.n;
  double* dec = qi + c.n;
  double* rr = dec + c.n;
  double* ri = rr + c.n;
  double* rd = ri + c.n;
  // Phasors at the first point and the step factors to the next.
  for (int i = 0; i < c.n; i += kLanes) {
    const Vd om = load(c.omega + i), kx = load(c.kx + i), ky = load(c.ky + i);
    const Vd k = load(c.k + i), a = load(c.amp + i);
    Vd cs, sn;
    kernels::sincos4((om * t + load(c.phase + i)) - (kx * x0 + ky * y0), &cs, &sn);
    store(qr + i, a * cs);
    store(qi + i, a * sn);
    store(dec + i, om * kernels::exp4(k * -d0));
    kernels::sincos4(-(kx * sx + ky * sy), &cs, &sn);
    store(rr + i, cs);
    store(ri + i, sn);
    store(rd + i, kernels::exp4(k * -sd));
  }
  // Sum at each point, then rotate and decay every phasor to the next;
  // two points per pass over the phasors.
  int p = 0;
  for (; p + 1 < n; p += 2) {
    Sums sum0, sum1;
    const bool advance = p + 2 < n;
    for (int i = 0; i < c.n; i += kLanes) {
      const Vd om = load(c.omega + i);
      const Vd r = load(rr + i), s = load(ri + i), e = load(rd + i);
      const Vd a0 = load(qr + i), b0 = load(qi + i), d0v = load(dec + i);
      sum0.add(a0, b0, d0v, om);
      const Vd a1 = a0 * r - b0 * s, b1 = a0 * s + b0 * r, d1 = d0v * e;
      sum1.add(a1, b1, d1, om);
      if (advance) {
        store(qr + i, a1 * r - b1 * s);
        store(qi + i, a1 * s + b1 * r);
        store(dec + i, d1 * e);
      }
    }
    out[p] = sum0.result(cos_heading, sin_heading);
    out[p + 1] = sum1.result(cos_heading, sin_heading);
  }
  if (p < n) {
    Sums sum;
    for (int i = 0; i < c.n; i += kLanes) {
      sum.add(load(qr + i), load(qi + i), load(dec + i), load(c.omega + i));
    }
    out[p] = sum.result(cos_heading, sin_heading);
  }
}

// The elevation on a grid, phasors advanced along each row.
AUVDIVE_OCEAN_CLONES
void elevation_on_grid(const Components& c, double t, double x0, double y0, double dx, double dy,
                       int nx, int ny, float* out) {
  double* qr = scratch(4 * static_cast<std::size_t>(c.n));
  double* qi = qr + c.n;
  double* rr = qi + c.n;
  double* ri = rr + c.n;
  for (int i = 0; i < c.n; i += kLanes) {
    Vd cs, sn;
    kernels::sincos4(load(c.kx + i) * -dx, &cs, &sn);
    store(rr + i, cs);
    store(ri + i, sn);
  }
  for (int j = 0; j < ny; ++j) {
    const double y = y0 + j * dy;
    for (int i = 0; i < c.n; i += kLanes) {
      const Vd psi =
          (load(c.omega + i) * t + load(c.phase + i)) - (load(c.kx + i) * x0 + load(c.ky + i) * y);
      Vd cs, sn;
      kernels::sincos4(psi, &cs, &sn);
      const Vd a = load(c.amp + i);
      store(qr + i, a * cs);
      store(qi + i, a * sn);
    }
    for (int ix = 0; ix < nx; ++ix) {
      Vd eta = splat(0.0);
      for (int i = 0; i < c.n; i += kLanes) {
        const Vd a = load(qr + i), b = load(qi + i);
        const Vd r = load(rr + i), s = load(ri + i);
        eta += a;
        store(qr + i, a * r - b * s);
        store(qi + i, a * s + b * r);
      }
      out[static_cast<std::size_t>(j) * nx + ix] = static_cast<float>(hsum(eta));
    }
  }
}

#pragma GCC pop_options

// True if the n points lie equally spaced on a line (to 1e-9 m), with the
// spacing in *sx, *sy, *sd.
bool equally_spaced(const double* x, const double* y, const double* d, int n, double* sx,
                    double* sy, double* sd) {
  auto at = [](const double* v, int p) { return v ? v[p] : 0.0; };
  *sx = (at(x, n - 1) - at(x, 0)) / (n - 1);
  *sy = (at(y, n - 1) - at(y, 0)) / (n - 1);
  *sd = (at(d, n - 1) - at(d, 0)) / (n - 1);
  constexpr double kTol = 1e-9;
  for (int p = 1; p < n - 1; ++p) {
    if (std::abs(at(x, p) - (at(x, 0) + p * *sx)) > kTol ||
        std::abs(at(y, p) - (at(y, 0) + p * *sy)) > kTol ||
        std::abs(at(d, p) - (at(d, 0) + p * *sd)) > kTol) {
      return false;
    }
  }
  return true;
}

}  // namespace

WaveField::WaveField(const SeaSpec& spec) : spec_(spec) {
  validate_sea_spec(spec);
  if (spec.spectrum == SpectrumType::kNone || spec.significant_height == 0.0) {
    precompute();
    return;
  }
  const TargetSpectrum target(spec);
  const int n = spec.components;
  const double d_omega = (spec.omega_max - spec.omega_min) / n;
  // Per component, in order: the frequency's place in its bin, then the phase.
  std::mt19937_64 rng(spec.seed);
  components_.reserve(n);
  for (int i = 0; i < n; ++i) {
    const double jitter = unit_uniform(rng());
    const double phase = 2.0 * M_PI * unit_uniform(rng());
    WaveComponent c;
    c.omega = spec.omega_min + (i + jitter) * d_omega;
    c.k = c.omega * c.omega / kGravity;
    c.amplitude = std::sqrt(2.0 * target.density(c.omega) * d_omega);
    c.phase = phase;
    components_.push_back(c);
  }
  precompute();
}

WaveField::WaveField(const SeaSpec& spec, std::vector<WaveComponent> components)
    : spec_(spec), components_(std::move(components)) {
  if (!std::isfinite(spec.heading)) throw std::invalid_argument("WaveField: heading not finite");
  for (const WaveComponent& c : components_) {
    if (!(c.omega > 0.0) || !std::isfinite(c.omega) || !(c.k > 0.0) || !std::isfinite(c.k) ||
        !(c.amplitude >= 0.0) || !std::isfinite(c.amplitude) || !std::isfinite(c.phase)) {
      throw std::invalid_argument(
          "WaveField: a component needs omega > 0, k > 0, amplitude >= 0, all finite");
    }
  }
  precompute();
}

std::shared_ptr<const WaveField> WaveField::calm() {
  static const std::shared_ptr<const WaveField> kCalm = [] {
    SeaSpec spec;
    spec.spectrum = SpectrumType::kNone;
    spec.significant_height = 0.0;
    return std::make_shared<const WaveField>(spec);
  }();
  return kCalm;
}

std::shared_ptr<const WaveField> WaveField::regular(double amplitude, double omega, double heading,
                                                    double phase) {
  SeaSpec spec;
  spec.spectrum = SpectrumType::kNone;
  spec.significant_height = 2.0 * amplitude;
  spec.period = 2.0 * M_PI / omega;
  spec.heading = heading;
  spec.components = 1;
  WaveComponent c{omega, omega * omega / kGravity, amplitude, phase};
  return std::make_shared<const WaveField>(spec, std::vector<WaveComponent>{c});
}

void WaveField::precompute() {
  cos_heading_ = std::cos(spec_.heading);
  sin_heading_ = std::sin(spec_.heading);
  const std::size_t n = components_.size();
  const std::size_t padded = (n + kLanes - 1) / kLanes * kLanes;
  omega_.assign(padded, 1.0);  // padding: unit frequency, zero amplitude
  k_.assign(padded, 1.0 / kGravity);
  amp_.assign(padded, 0.0);
  phase_.assign(padded, 0.0);
  kx_.assign(padded, 0.0);
  ky_.assign(padded, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    const WaveComponent& c = components_[i];
    omega_[i] = c.omega;
    k_[i] = c.k;
    amp_[i] = c.amplitude;
    phase_[i] = c.phase;
    kx_[i] = c.k * cos_heading_;
    ky_[i] = c.k * sin_heading_;
  }
}

double WaveField::spectral_moment(int order) const {
  double m = 0.0;
  for (const WaveComponent& c : components_) {
    m += 0.5 * c.amplitude * c.amplitude * std::pow(c.omega, order);
  }
  return m;
}

double WaveField::elevation(double t, double x, double y) const {
  if (is_calm()) return 0.0;
  PointKinematics k;
  const double depth = 0.0;
  kinematics(t, &x, &y, &depth, 1, &k);
  return k.eta;
}

void WaveField::kinematics(double t, const double* x, const double* y, const double* depth, int n,
                           PointKinematics* out) const {
  if (n <= 0) return;
  if (is_calm()) {
    std::fill(out, out + n, PointKinematics{});
    return;
  }
  double sx, sy, sd;
  if (n >= 3 && equally_spaced(x, y, depth, n, &sx, &sy, &sd)) {
    const double d0 = depth ? depth[0] : 0.0;
    if (d0 >= 0.0 && d0 + (n - 1) * sd >= 0.0) {
      kinematics_on_line(t, x ? x[0] : 0.0, y ? y[0] : 0.0, d0, sx, sy, sd, n, out);
      return;
    }
  }
  const Components c{omega_.data(),
                     k_.data(),
                     amp_.data(),
                     phase_.data(),
                     kx_.data(),
                     ky_.data(),
                     static_cast<int>(omega_.size())};
  kinematics_at_points(c, t, x, y, depth, n, cos_heading_, sin_heading_, out);
}

void WaveField::kinematics_on_line(double t, double x0, double y0, double depth0, double sx,
                                   double sy, double sdepth, int n, PointKinematics* out) const {
  if (n <= 0) return;
  if (is_calm()) {
    std::fill(out, out + n, PointKinematics{});
    return;
  }
  const Components c{omega_.data(),
                     k_.data(),
                     amp_.data(),
                     phase_.data(),
                     kx_.data(),
                     ky_.data(),
                     static_cast<int>(omega_.size())};
  // Above the mean surface the decay is clamped at depth 0, which a
  // geometric progression cannot follow: take the general path there.
  if (depth0 < 0.0 || depth0 + (n - 1) * sdepth < 0.0) {
    std::vector<double> x(n), y(n), d(n);
    for (int p = 0; p < n; ++p) {
      x[p] = x0 + p * sx;
      y[p] = y0 + p * sy;
      d[p] = depth0 + p * sdepth;
    }
    kinematics_at_points(c, t, x.data(), y.data(), d.data(), n, cos_heading_, sin_heading_, out);
    return;
  }
  kinematics_along_line(c, t, x0, y0, depth0, sx, sy, sdepth, n, cos_heading_, sin_heading_, out);
}

void WaveField::elevation_grid(double t, double x0, double y0, double dx, double dy, int nx, int ny,
                               float* out) const {
  if (nx <= 0 || ny <= 0) return;
  if (is_calm()) {
    std::fill(out, out + static_cast<std::size_t>(nx) * ny, 0.0f);
    return;
  }
  const Components c{omega_.data(),
                     k_.data(),
                     amp_.data(),
                     phase_.data(),
                     kx_.data(),
                     ky_.data(),
                     static_cast<int>(omega_.size())};
  elevation_on_grid(c, t, x0, y0, dx, dy, nx, ny, out);
}

}  // namespace auvdive::ocean
