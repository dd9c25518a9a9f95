// Welch spectra of wave records with a radix-2 FFT.
#include "src/ocean/realized_spectrum.h"

#include <cmath>
#include <complex>
#include <stdexcept>
#include <string>

namespace auvdive::ocean {
namespace {

// In-place iterative radix-2 FFT (n a power of two).
void fft(std::vector<std::complex<double>>& a) {
  const std::size_t n = a.size();
  // bit-reversal permutation
  for (std::size_t i = 1, j = 0; i < n; ++i) {
    std::size_t bit = n >> 1;
    for (; j & bit; bit >>= 1) j ^= bit;
    j ^= bit;
    if (i < j) std::swap(a[i], a[j]);
  }
  // butterflies, twiddles from the angle directly (no recurrence drift)
  for (std::size_t len = 2; len <= n; len <<= 1) {
    const double ang = -2.0 * M_PI / static_cast<double>(len);
    for (std::size_t i = 0; i < n; i += len) {
      for (std::size_t k = 0; k < len / 2; ++k) {
        const std::complex<double> w = std::polar(1.0, ang * static_cast<double>(k));
        const std::complex<double> u = a[i + k], v = a[i + k + len / 2] * w;
        a[i + k] = u + v;
        a[i + k + len / 2] = u - v;
      }
    }
  }
}

}  // namespace

SpectrumEstimate welch_spectrum(const std::vector<double>& series, double dt, int segment_length) {
  if (!(dt > 0.0) || !std::isfinite(dt)) {
    throw std::invalid_argument("welch_spectrum: dt must be finite and > 0");
  }
  const int n = segment_length;
  if (n < 8 || (n & (n - 1)) != 0) {
    throw std::invalid_argument("welch_spectrum: segment length must be a power of two >= 8, got " +
                                std::to_string(n));
  }
  if (series.size() < static_cast<std::size_t>(n)) {
    throw std::invalid_argument("welch_spectrum: " + std::to_string(series.size()) +
                                " samples are fewer than one segment of " + std::to_string(n));
  }
  // The Hann window and its power, for the density scaling.
  std::vector<double> window(n);
  double window_power = 0.0;
  for (int i = 0; i < n; ++i) {
    window[i] = 0.5 - 0.5 * std::cos(2.0 * M_PI * i / n);
    window_power += window[i] * window[i];
  }
  SpectrumEstimate est;
  const int bins = n / 2 + 1;
  est.d_omega = 2.0 * M_PI / (n * dt);
  est.omega.resize(bins);
  est.density.assign(bins, 0.0);
  for (int j = 0; j < bins; ++j) est.omega[j] = j * est.d_omega;
  // Average the windowed periodograms of half-overlapping segments.
  std::vector<std::complex<double>> buf(n);
  for (std::size_t start = 0; start + n <= series.size(); start += n / 2) {
    double mean = 0.0;
    for (int i = 0; i < n; ++i) mean += series[start + i];
    mean /= n;
    for (int i = 0; i < n; ++i) buf[i] = (series[start + i] - mean) * window[i];
    fft(buf);
    for (int j = 0; j < bins; ++j) {
      // one-sided: interior bins carry the negative frequencies too
      const double fold = (j == 0 || j == n / 2) ? 1.0 : 2.0;
      est.density[j] += fold * std::norm(buf[j]);
    }
    ++est.segments;
  }
  // Parseval: sum_j |X_j|^2 = n sum (w x)^2, so |X_j|^2 / (n sum w^2) is
  // the variance in bin j; per rad/s divide by d_omega.
  const double scale = 1.0 / (n * window_power * est.segments * est.d_omega);
  for (double& d : est.density) d *= scale;
  return est;
}

double estimate_moment(const SpectrumEstimate& s, int order) {
  double m = 0.0;
  for (std::size_t j = 0; j < s.density.size(); ++j) {
    m += s.density[j] * std::pow(s.omega[j], order) * s.d_omega;
  }
  return m;
}

double estimate_peak_frequency(const SpectrumEstimate& s) {
  std::size_t best = 0;
  for (std::size_t j = 1; j < s.density.size(); ++j) {
    if (s.density[j] > s.density[best]) best = j;
  }
  return s.density.empty() ? 0.0 : s.omega[best];
}

double standard_deviation(const std::vector<double>& series) {
  if (series.empty()) return 0.0;
  double mean = 0.0;
  for (double v : series) mean += v;
  mean /= static_cast<double>(series.size());
  double var = 0.0;
  for (double v : series) var += (v - mean) * (v - mean);
  return std::sqrt(var / static_cast<double>(series.size()));
}

double significant_height_of(const std::vector<double>& elevation) {
  return 4.0 * standard_deviation(elevation);
}

}  // namespace auvdive::ocean
