// Wave kinematics at fixed points by a phasor recurrence in time.
#include "src/ocean/wave_probe.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "src/ocean/phasor_kernels.h"

// The kernels pass vectors by value only between inlined functions.
#pragma GCC diagnostic ignored "-Wpsabi"

namespace auvdive::ocean {
namespace {

using kernels::kLanes;
using kernels::load;
using kernels::store;
using kernels::Sums;
using kernels::Vd;

// The kernel may fuse multiplies and adds (FMA where the clone has it).
#pragma GCC push_options
#pragma GCC optimize("fp-contract=fast")

// Sums every point and rotates its phasors one step on.
AUVDIVE_OCEAN_CLONES
void sum_and_rotate(int points, int n, const double* omega, const double* rot_re,
                    const double* rot_im, double* q_re, double* q_im, const double* decay,
                    double cos_heading, double sin_heading, PointKinematics* out) {
  for (int p = 0; p < points; ++p) {
    double* qr = q_re + static_cast<std::size_t>(p) * n;
    double* qi = q_im + static_cast<std::size_t>(p) * n;
    const double* d = decay + static_cast<std::size_t>(p) * n;
    Sums sum;
    for (int i = 0; i < n; i += kLanes) {
      const Vd a = load(qr + i), b = load(qi + i);
      sum.add(a, b, load(d + i), load(omega + i));
      const Vd r = load(rot_re + i), s = load(rot_im + i);
      store(qr + i, a * r - b * s);
      store(qi + i, a * s + b * r);
    }
    out[p] = sum.result(cos_heading, sin_heading);
  }
}

#pragma GCC pop_options

}  // namespace

WaveProbe::WaveProbe(std::shared_ptr<const WaveField> waves, std::vector<double> x,
                     std::vector<double> y, std::vector<double> depth, double vx, double vy,
                     double t0, double dt, int reanchor_steps)
    : waves_(std::move(waves)),
      x_(std::move(x)),
      y_(std::move(y)),
      depth_(std::move(depth)),
      vx_(vx),
      vy_(vy),
      t0_(t0),
      dt_(dt),
      reanchor_steps_(reanchor_steps) {
  if (!waves_) throw std::invalid_argument("WaveProbe: no wave field");
  if (y_.size() != x_.size() || depth_.size() != x_.size()) {
    throw std::invalid_argument("WaveProbe: x, y and depth differ in length");
  }
  if (!(dt_ > 0.0) || !std::isfinite(dt_) || !std::isfinite(t0_)) {
    throw std::invalid_argument("WaveProbe: dt must be finite and > 0");
  }
  if (reanchor_steps_ < 0) throw std::invalid_argument("WaveProbe: reanchor_steps < 0");
  const auto& comps = waves_->components();
  n_ = static_cast<int>((comps.size() + kLanes - 1) / kLanes * kLanes);
  const std::size_t pairs = static_cast<std::size_t>(n_) * x_.size();
  omega_.assign(n_, 0.0);
  rot_re_.assign(n_, 1.0);
  rot_im_.assign(n_, 0.0);
  q_re_.assign(pairs, 0.0);
  q_im_.assign(pairs, 0.0);
  decay_.assign(pairs, 0.0);
  out_.assign(x_.size(), PointKinematics{});
  // The step rotation at the encounter frequency, and the decays.
  const double ch = std::cos(waves_->spec().heading), sh = std::sin(waves_->spec().heading);
  for (std::size_t i = 0; i < comps.size(); ++i) {
    const WaveComponent& c = comps[i];
    const double omega_e = c.omega - c.k * (vx_ * ch + vy_ * sh);
    omega_[i] = c.omega;
    rot_re_[i] = std::cos(omega_e * dt_);
    rot_im_[i] = std::sin(omega_e * dt_);
    for (std::size_t p = 0; p < x_.size(); ++p) {
      decay_[p * n_ + i] = c.omega * std::exp(-c.k * std::max(depth_[p], 0.0));
    }
  }
  anchor();
  evaluate();
}

void WaveProbe::anchor() {
  const auto& comps = waves_->components();
  const double t = time();
  const double ch = std::cos(waves_->spec().heading), sh = std::sin(waves_->spec().heading);
  for (std::size_t p = 0; p < x_.size(); ++p) {
    const double xe = x_[p] + vx_ * t, ye = y_[p] + vy_ * t;
    for (std::size_t i = 0; i < comps.size(); ++i) {
      const WaveComponent& c = comps[i];
      const double psi = c.omega * t - c.k * (xe * ch + ye * sh) + c.phase;
      q_re_[p * n_ + i] = c.amplitude * std::cos(psi);
      q_im_[p * n_ + i] = c.amplitude * std::sin(psi);
    }
  }
}

void WaveProbe::evaluate() {
  // Sums at time() and leaves the phasors at time() + dt.
  sum_and_rotate(size(), n_, omega_.data(), rot_re_.data(), rot_im_.data(), q_re_.data(),
                 q_im_.data(), decay_.data(), waves_->course_cosine(), waves_->course_sine(),
                 out_.data());
}

void WaveProbe::step() {
  ++steps_;
  if (reanchor_steps_ > 0 && steps_ % reanchor_steps_ == 0) anchor();
  evaluate();
}

}  // namespace auvdive::ocean
