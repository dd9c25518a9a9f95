// Welch's estimate: a sinusoid's power, white noise's flat level, and a
// realized sea against its target spectrum.
#include "src/ocean/realized_spectrum.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>

#include "src/ocean/wave_field.h"

namespace auvdive::ocean {
namespace {

TEST(RealizedSpectrumTest, SinusoidPowerLandsAtItsFrequency) {
  const double dt = 0.1, omega = 2 * M_PI * 40 / (256 * dt), a = 0.7;  // on bin 40
  std::vector<double> x(4096);
  for (std::size_t i = 0; i < x.size(); ++i) x[i] = 3.0 + a * std::cos(omega * i * dt + 0.3);
  const SpectrumEstimate s = welch_spectrum(x, dt, 256);
  EXPECT_EQ(s.segments, 31);
  EXPECT_NEAR(estimate_peak_frequency(s), omega, 1e-12);
  // total variance a^2/2 (the mean is removed), within the Hann leakage
  EXPECT_NEAR(estimate_moment(s, 0), a * a / 2, 1e-3 * a * a);
  // Hann spreads it over bins j-1, j, j+1 in the ratios 1/6, 2/3, 1/6, so
  // m2/m0 = omega^2 + d_omega^2 / 3.
  EXPECT_NEAR(estimate_moment(s, 2) / estimate_moment(s, 0),
              omega * omega + s.d_omega * s.d_omega / 3, 1e-6 * omega * omega);
}

// White noise of variance v sampled at dt: S = v dt / pi on [0, pi/dt].
TEST(RealizedSpectrumTest, WhiteNoiseIsFlat) {
  std::mt19937_64 rng(7);
  std::normal_distribution<double> n(0.0, 2.0);
  std::vector<double> x(1 << 16);
  for (double& v : x) v = n(rng);
  const double dt = 0.5;
  const SpectrumEstimate s = welch_spectrum(x, dt, 512);
  double mean = 0;
  for (std::size_t j = 1; j + 1 < s.density.size(); ++j) mean += s.density[j];
  mean /= s.density.size() - 2;
  EXPECT_NEAR(mean / (4.0 * dt / M_PI), 1.0, 0.01);
  EXPECT_NEAR(estimate_moment(s, 0) / 4.0, 1.0, 0.02);
}

// An hour of the paper's sea at a fixed point: the estimate follows the
// target where the energy is (each bin averages ~55 segments: ~14 % scatter).
TEST(RealizedSpectrumTest, RealizedSeaFollowsItsTarget) {
  const SeaSpec spec;
  const WaveField f(spec);
  const double dt = 0.25;
  std::vector<double> eta;
  for (double t = 0; t < 3600; t += dt) eta.push_back(f.elevation(t, 0.0));
  const SpectrumEstimate s = welch_spectrum(eta, dt, 256);
  EXPECT_NEAR(4 * std::sqrt(estimate_moment(s, 0)) / 0.88, 1.0, 0.05);
  EXPECT_NEAR(significant_height_of(eta) / 0.88, 1.0, 0.05);
  EXPECT_NEAR(2 * M_PI / estimate_peak_frequency(s), 7.5, 1.0);  // bins are 0.1 rad/s wide
  const TargetSpectrum target(spec);
  double ratio = 0;
  int n = 0;
  for (std::size_t j = 0; j < s.omega.size(); ++j) {
    if (s.omega[j] > 0.7 && s.omega[j] < 1.6) {
      ratio += s.density[j] / target.density(s.omega[j]);
      ++n;
    }
  }
  EXPECT_NEAR(ratio / n, 1.0, 0.1);
}

TEST(RealizedSpectrumTest, RejectsBadInput) {
  const std::vector<double> x(100, 1.0);
  EXPECT_THROW(welch_spectrum(x, 0.0, 32), std::invalid_argument);
  EXPECT_THROW(welch_spectrum(x, 0.1, 48), std::invalid_argument);
  EXPECT_THROW(welch_spectrum(x, 0.1, 128), std::invalid_argument);
  EXPECT_EQ(standard_deviation({}), 0.0);
}

}  // namespace
}  // namespace auvdive::ocean
