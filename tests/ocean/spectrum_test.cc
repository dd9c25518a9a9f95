// Spectra: closed forms, period conventions, JONSWAP normalization and the
// m0 of the discretized sea.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "src/ocean/wave_field.h"

namespace auvdive::ocean {
namespace {

SeaSpec paper_sea() {
  SeaSpec s;  // the defaults are the paper's sea: PM, Hs 0.88 m, T0 7.5 s
  return s;
}

// The closed form 5/16 Hs^2 w0^4 w^-5 exp(-5/4 (w0/w)^4), whose constants
// are the ITTC / Bretschneider A = 487 Hs^2 / T0^4, B = 1949 / T0^4
// (reference Sec. 4) to the digits printed.
TEST(SpectrumTest, PiersonMoskowitzMatchesTheIttcConstants) {
  const SeaSpec s = paper_sea();
  const double w0 = 2 * M_PI / s.period, hs2 = s.significant_height * s.significant_height;
  for (double w : {0.5, 0.7, 0.838, 1.0, 1.5, 2.5}) {
    const double closed =
        5.0 / 16 * hs2 * std::pow(w0, 4) * std::pow(w, -5) * std::exp(-1.25 * std::pow(w0 / w, 4));
    EXPECT_NEAR(spectral_density(s, w) / closed, 1.0, 1e-12) << "omega " << w;
  }
  EXPECT_NEAR(5.0 / 16 * std::pow(2 * M_PI, 4), 487.0, 0.5);
  EXPECT_NEAR(1.25 * std::pow(2 * M_PI, 4), 1949.0, 1.0);
  EXPECT_EQ(spectral_density(s, 0.0), 0.0);
  EXPECT_EQ(spectral_density(s, -1.0), 0.0);
}

TEST(SpectrumTest, PiersonMoskowitzZerothMomentIsHsSquaredOver16) {
  const TargetSpectrum t(paper_sea());
  const double m0 = 0.88 * 0.88 / 16.0;
  EXPECT_NEAR(t.moment(0), m0, 1e-12);
  // the quadrature over (0, inf), independent of the closed form
  EXPECT_NEAR(t.moment(0, 0.0, INFINITY) / m0, 1.0, 1e-6);
  EXPECT_NEAR(t.peak_frequency(), 2 * M_PI / 7.5, 1e-12);
  EXPECT_NEAR(t.peak_period(), 7.5, 1e-12);
}

// Period relations of the two-parameter PM spectrum: T1 = T0 / 1.2957,
// Tz = 0.7104 T0 (from the Gamma-function moments; the reference's table
// rounds to T0 = 1.2965 T1 and Tz = 0.710 T0).
TEST(SpectrumTest, PeriodConventionsOfPiersonMoskowitz) {
  SeaSpec s = paper_sea();
  s.convention = PeriodConvention::kMean;
  s.period = 7.5 / 1.2957;
  EXPECT_NEAR(TargetSpectrum(s).peak_period(), 7.5, 2e-3);
  s.convention = PeriodConvention::kZeroCrossing;
  s.period = 0.7104 * 7.5;
  EXPECT_NEAR(TargetSpectrum(s).peak_period(), 7.5, 2e-3);
  // The named period is recovered from the spectrum's own moments.
  for (auto conv : {PeriodConvention::kMean, PeriodConvention::kZeroCrossing}) {
    s.convention = conv;
    s.period = 6.0;
    const TargetSpectrum t(s);
    const double m0 = t.moment(0, 0, INFINITY), m1 = t.moment(1, 0, INFINITY),
                 m2 = t.moment(2, 0, INFINITY);
    const double named =
        conv == PeriodConvention::kMean ? 2 * M_PI * m0 / m1 : 2 * M_PI * std::sqrt(m0 / m2);
    EXPECT_NEAR(named, 6.0, 1e-4);
  }
  // ITTC's mean-period constants A = 173 Hs^2 / T1^4, B = 691 / T1^4.
  s.convention = PeriodConvention::kMean;
  s.period = 5.8;
  const double t4 = std::pow(s.period, 4);
  for (double w : {0.7, 1.0, 1.4}) {
    const double ittc =
        173.0 * 0.88 * 0.88 / t4 * std::pow(w, -5) * std::exp(-691.0 / t4 / std::pow(w, 4));
    EXPECT_NEAR(spectral_density(s, w) / ittc, 1.0, 5e-3);
  }
}

TEST(SpectrumTest, JonswapIsNormalizedToHsSquaredOver16) {
  for (double gamma : {1.0, 2.0, 3.3, 7.0}) {
    SeaSpec s = paper_sea();
    s.spectrum = SpectrumType::kJonswap;
    s.jonswap_gamma = gamma;
    const TargetSpectrum t(s);
    // the log-grid quadrature against the normalization computed on a
    // linear grid near the peak
    EXPECT_NEAR(t.moment(0, 0.0, INFINITY) / (0.88 * 0.88 / 16), 1.0, 1e-5) << gamma;
    // the common fit A_gamma = 1 - 0.287 ln(gamma) (DNV-RP-C205) to ~1.5 %
    EXPECT_NEAR(t.normalization(), 1.0 - 0.287 * std::log(gamma), 0.015) << gamma;
    // the peak is enhanced by gamma at omega_0 relative to the PM shape
    SeaSpec pm = s;
    pm.spectrum = SpectrumType::kPiersonMoskowitz;
    const double w0 = t.peak_frequency();
    EXPECT_NEAR(t.density(w0) / spectral_density(pm, w0), gamma * t.normalization(), 1e-12);
    // and far from the peak it is the PM shape times the normalization
    EXPECT_NEAR(t.density(3 * w0) / spectral_density(pm, 3 * w0), t.normalization(), 1e-9);
  }
}

TEST(SpectrumTest, JonswapPeakPeriodConventions) {
  SeaSpec s = paper_sea();
  s.spectrum = SpectrumType::kJonswap;
  s.convention = PeriodConvention::kZeroCrossing;
  s.period = 5.5;
  const TargetSpectrum t(s);
  const double tz = 2 * M_PI * std::sqrt(t.moment(0, 0, INFINITY) / t.moment(2, 0, INFINITY));
  EXPECT_NEAR(tz, 5.5, 1e-4);
  // A peakier spectrum has its mean period closer to its peak period.
  EXPECT_LT(t.peak_period() / tz, 1.4077);
  EXPECT_GT(t.peak_period() / tz, 1.1);
}

// The discretized sea: m0 = sum a^2/2 equals Hs^2/16 within 1 % over the
// default band 0.3-3.0 rad/s (0.76 % of the PM energy lies above 3 rad/s,
// 0.5 % of JONSWAP's). Against the band-limited target, the random
// frequency in each bin makes the sum scatter by 0.11 % (PM) and 0.33 %
// (JONSWAP, whose narrow peak spans a few bins) from seed to seed (std
// over 300 seeds); the tolerances are four of those.
TEST(SpectrumTest, DiscretizedZerothMomentWithinOnePercent) {
  for (auto type : {SpectrumType::kPiersonMoskowitz, SpectrumType::kJonswap}) {
    for (std::uint64_t seed : {1u, 2u, 77u}) {
      SeaSpec s = paper_sea();
      s.spectrum = type;
      s.seed = seed;
      const WaveField f(s);
      ASSERT_EQ(f.components().size(), 271u);
      const double m0 = 0.88 * 0.88 / 16;
      EXPECT_NEAR(f.spectral_moment(0) / m0, 1.0, 0.01);
      // and it follows the band-limited target closely
      const double band = TargetSpectrum(s).moment(0, s.omega_min, s.omega_max);
      const double tol = type == SpectrumType::kJonswap ? 1.3e-2 : 4.4e-3;
      EXPECT_NEAR(f.spectral_moment(0) / band, 1.0, tol);
    }
  }
}

TEST(SpectrumTest, ComponentsLieOneInEachBin) {
  const SeaSpec s = paper_sea();
  const WaveField f(s);
  const double dw = (s.omega_max - s.omega_min) / s.components;
  for (int i = 0; i < s.components; ++i) {
    const WaveComponent& c = f.components()[i];
    EXPECT_GE(c.omega, s.omega_min + i * dw);
    EXPECT_LT(c.omega, s.omega_min + (i + 1) * dw);
    EXPECT_NEAR(c.k, c.omega * c.omega / 9.81, 1e-15);
    EXPECT_NEAR(c.amplitude, std::sqrt(2 * spectral_density(s, c.omega) * dw), 1e-15);
    EXPECT_GE(c.phase, 0.0);
    EXPECT_LT(c.phase, 2 * M_PI);
  }
}

TEST(SpectrumTest, BadSpecsAreRejected) {
  SeaSpec s = paper_sea();
  s.components = 0;
  EXPECT_THROW(WaveField{s}, std::invalid_argument);
  s = paper_sea();
  s.omega_min = 3.0;
  s.omega_max = 1.0;
  EXPECT_THROW(WaveField{s}, std::invalid_argument);
  s = paper_sea();
  s.period = 0.0;
  EXPECT_THROW(TargetSpectrum{s}, std::invalid_argument);
  s = paper_sea();
  s.significant_height = -1.0;
  EXPECT_THROW(WaveField{s}, std::invalid_argument);
  s = paper_sea();
  s.significant_height = NAN;
  EXPECT_THROW(WaveField{s}, std::invalid_argument);
  s = paper_sea();
  s.spectrum = SpectrumType::kJonswap;
  s.jonswap_gamma = 0.5;
  EXPECT_THROW(WaveField{s}, std::invalid_argument);
  // none: a calm sea whatever the other fields say
  s.spectrum = SpectrumType::kNone;
  EXPECT_TRUE(WaveField(s).is_calm());
}

}  // namespace
}  // namespace auvdive::ocean
