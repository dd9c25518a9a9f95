// Wave spectra: two-parameter Pierson-Moskowitz and JONSWAP, their period
// conventions and moments.
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "src/ocean/wave_field.h"

namespace auvdive::ocean {
namespace {

constexpr double kTwoPi = 2.0 * M_PI;

// The unit PM shape (Hs = 1, w0 = 1): 5/16 u^-5 exp(-5/4 u^-4).
double pm_unit(double u) {
  if (u <= 0.0) return 0.0;
  const double u4 = u * u * u * u;
  return 5.0 / 16.0 / (u4 * u) * std::exp(-1.25 / u4);
}

// JONSWAP's peak enhancement gamma^r at u = w / w0.
double peak_enhancement(double gamma, double u) {
  if (gamma == 1.0) return 1.0;
  const double sigma = u <= 1.0 ? 0.07 : 0.09;
  const double d = (u - 1.0) / sigma;
  return std::pow(gamma, std::exp(-0.5 * d * d));
}

// Composite Simpson over [a, b] with n (even) intervals.
template <typename F>
double simpson(F f, double a, double b, int n) {
  const double h = (b - a) / n;
  double sum = f(a) + f(b);
  for (int i = 1; i < n; ++i) sum += f(a + i * h) * (i % 2 ? 4.0 : 2.0);
  return sum * h / 3.0;
}

// int_0^inf pm_unit(u) u^n du = 1/16 (5/4)^(n/4) Gamma(1 - n/4), n < 4.
double pm_unit_moment(int order) {
  return std::pow(1.25, order / 4.0) * std::tgamma(1.0 - order / 4.0) / 16.0;
}

// int_0^inf pm_unit(u) u^n (gamma^r - 1) du: the JONSWAP excess, which
// lives within a few sigma of the peak (gamma^r - 1 < 1e-10 beyond
// |u - 1| > 0.6).
double jonswap_excess_moment(double gamma, int order) {
  if (gamma == 1.0) return 0.0;
  auto f = [&](double u) {
    return pm_unit(u) * std::pow(u, order) * (peak_enhancement(gamma, u) - 1.0);
  };
  return simpson(f, 0.4, 1.0, 4000) + simpson(f, 1.0, 1.8, 4000);
}

}  // namespace

void validate_sea_spec(const SeaSpec& spec) {
  auto fail = [](const std::string& what) { throw std::invalid_argument("SeaSpec: " + what); };
  if (!(spec.significant_height >= 0.0) || !std::isfinite(spec.significant_height)) {
    fail("significant_height must be finite and >= 0, got " +
         std::to_string(spec.significant_height));
  }
  if (spec.spectrum == SpectrumType::kNone) return;
  if (!(spec.period > 0.0) || !std::isfinite(spec.period)) {
    fail("period must be finite and > 0, got " + std::to_string(spec.period));
  }
  if (!(spec.jonswap_gamma >= 1.0) || !std::isfinite(spec.jonswap_gamma)) {
    fail("jonswap_gamma must be >= 1, got " + std::to_string(spec.jonswap_gamma));
  }
  if (!std::isfinite(spec.heading)) fail("heading must be finite");
  if (spec.components < 1) {
    fail("components must be >= 1, got " + std::to_string(spec.components));
  }
  if (!(spec.omega_min > 0.0) || !(spec.omega_max > spec.omega_min) ||
      !std::isfinite(spec.omega_max)) {
    fail("the band needs 0 < omega_min < omega_max, got [" + std::to_string(spec.omega_min) + ", " +
         std::to_string(spec.omega_max) + "]");
  }
}

double shape_moment_ratio(double gamma, int order) {
  const double m0 = pm_unit_moment(0) + jonswap_excess_moment(gamma, 0);
  const double mn = pm_unit_moment(order) + jonswap_excess_moment(gamma, order);
  return mn / m0;
}

TargetSpectrum::TargetSpectrum(const SeaSpec& spec)
    : type_(spec.spectrum), hs_(spec.significant_height) {
  validate_sea_spec(spec);
  if (type_ == SpectrumType::kNone) return;
  gamma_ = type_ == SpectrumType::kJonswap ? spec.jonswap_gamma : 1.0;
  // m0 of the enhanced unit shape must stay 1/16.
  norm_ = pm_unit_moment(0) / (pm_unit_moment(0) + jonswap_excess_moment(gamma_, 0));
  // The peak frequency from the named period.
  switch (spec.convention) {
    case PeriodConvention::kPeak:
      omega_peak_ = kTwoPi / spec.period;
      break;
    case PeriodConvention::kMean:  // T1 = 2 pi m0 / m1 = 2 pi / (w0 r1)
      omega_peak_ = kTwoPi / (spec.period * shape_moment_ratio(gamma_, 1));
      break;
    case PeriodConvention::kZeroCrossing:  // Tz = 2 pi / (w0 sqrt(r2))
      omega_peak_ = kTwoPi / (spec.period * std::sqrt(shape_moment_ratio(gamma_, 2)));
      break;
  }
}

double TargetSpectrum::peak_period() const {
  return omega_peak_ > 0.0 ? kTwoPi / omega_peak_ : 0.0;
}

double TargetSpectrum::density(double omega) const {
  if (type_ == SpectrumType::kNone || omega <= 0.0) return 0.0;
  // S(w) = Hs^2 / w0 * unit(w / w0)
  const double u = omega / omega_peak_;
  return norm_ * hs_ * hs_ / omega_peak_ * pm_unit(u) * peak_enhancement(gamma_, u);
}

double TargetSpectrum::moment(int order, double omega_lo, double omega_hi) const {
  if (type_ == SpectrumType::kNone || omega_hi <= omega_lo) return 0.0;
  // In u = w / w0, with the upper tail past u = 50 in closed form (there
  // S ~ 5/16 u^-5 to better than 1e-6).
  const double lo = std::max(omega_lo, 0.0) / omega_peak_;
  const double hi = omega_hi / omega_peak_;
  auto f = [&](double u) { return pm_unit(u) * std::pow(u, order) * peak_enhancement(gamma_, u); };
  const double cut = std::min(hi, 50.0);
  double sum = 0.0;
  if (cut > lo) {
    // Simpson on a log grid resolves both the peak and the tail.
    const double a = std::log(std::max(lo, 0.05)), b = std::log(cut);
    if (b > a) sum += simpson([&](double s) { return f(std::exp(s)) * std::exp(s); }, a, b, 20000);
  }
  if (hi > 50.0 && order < 4) {
    const double p = order - 4;  // int u^(order-5) du
    const double upper = std::isinf(hi) ? 0.0 : std::pow(hi, p);
    sum += 5.0 / 16.0 * (upper - std::pow(std::max(lo, 50.0), p)) / p;
  }
  return norm_ * hs_ * hs_ * std::pow(omega_peak_, order) * sum;
}

double TargetSpectrum::moment(int order) const {
  if (type_ == SpectrumType::kNone) return 0.0;
  if (order >= 4) return std::numeric_limits<double>::infinity();  // the w^-5 tail
  const double unit = norm_ * (pm_unit_moment(order) + jonswap_excess_moment(gamma_, order));
  return hs_ * hs_ * std::pow(omega_peak_, order) * unit;
}

double spectral_density(const SeaSpec& spec, double omega) {
  return TargetSpectrum(spec).density(omega);
}

}  // namespace auvdive::ocean
