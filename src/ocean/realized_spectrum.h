// What a wave record realized: its one-sided spectrum by Welch's method
// and the sea-state numbers read off it.
#pragma once

#include <vector>

namespace auvdive::ocean {

// A one-sided spectral density estimate S(omega) [unit^2 s / rad] on
// equally spaced frequencies omega_j = j d_omega, j = 0 .. segment/2.
struct SpectrumEstimate {
  std::vector<double> omega;
  std::vector<double> density;
  double d_omega = 0.0;
  int segments = 0;  // how many were averaged
};

// Welch's estimate of a series sampled every dt: segments of
// `segment_length` samples (a power of two), 50 % overlap, Hann window,
// each segment's mean removed, scaled so that sum(density) d_omega equals
// the variance of the series. Throws std::invalid_argument if dt <= 0,
// the segment length is not a power of two >= 8, or the series is shorter
// than one segment.
SpectrumEstimate welch_spectrum(const std::vector<double>& series, double dt, int segment_length);

// The moment sum S(omega_j) omega_j^n d_omega of an estimate.
double estimate_moment(const SpectrumEstimate& s, int order);

// The frequency of the estimate's largest density (0 if it is empty).
double estimate_peak_frequency(const SpectrumEstimate& s);

// Statistics of a record: Hs = 4 sqrt(variance) and the std.
double significant_height_of(const std::vector<double>& elevation);
double standard_deviation(const std::vector<double>& series);

}  // namespace auvdive::ocean
