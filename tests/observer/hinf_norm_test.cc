// H-infinity norm and spectral radius against analytic answers and a
// dense frequency sweep.
#include "controllers/observer/hinf_norm.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace auvdive {
namespace {

using Eigen::MatrixXd;

MatrixXd scalar(double v) {
  return MatrixXd::Constant(1, 1, v);
}

MatrixXd damped_rotation(double r, double phi) {
  MatrixXd A(2, 2);
  A << std::cos(phi), -std::sin(phi), std::sin(phi), std::cos(phi);
  return r * A;
}

TEST(HinfNormTest, FirstOrderSystems) {
  // e+ = a e + b w: |b / (z - a)| peaks at z = sign(a): |b| / (1 - |a|).
  // (A maximum is flat, so its frequency is only resolved to about the
  // square root of the rounding error.)
  HinfNorm h = discrete_hinf_norm(scalar(0.5), scalar(2.0));
  EXPECT_NEAR(h.norm, 4.0, 1e-12);
  EXPECT_NEAR(h.frequency, 0.0, 1e-6);
  h = discrete_hinf_norm(scalar(-0.7), scalar(1.0));
  EXPECT_NEAR(h.norm, 1.0 / 0.3, 1e-9);
  EXPECT_NEAR(h.frequency, M_PI, 1e-6);
}

TEST(HinfNormTest, SharpResonanceOfANormalMatrix) {
  // A = r R(phi) is normal: ||(zI - A)^-1|| = 1 / min |z - lambda|, peak
  // 1 / (1 - r) at theta = phi.
  const double r = 0.999, phi = 0.7;
  const HinfNorm h = discrete_hinf_norm(damped_rotation(r, phi), MatrixXd::Identity(2, 2));
  EXPECT_NEAR(h.norm, 1.0 / (1.0 - r), 1e-6 / (1.0 - r));
  EXPECT_NEAR(h.frequency, phi, 1e-6);
}

TEST(HinfNormTest, MatchesADenseFrequencySweep) {
  // a fixed stable 4x4 system with two resonances, 2 inputs, 3 outputs
  MatrixXd A = MatrixXd::Zero(4, 4);
  A.topLeftCorner(2, 2) = damped_rotation(0.95, 0.4);
  A.bottomRightCorner(2, 2) = damped_rotation(0.9, 2.1);
  A(0, 2) = 0.3;
  A(1, 3) = -0.2;
  A(3, 0) = 0.05;
  MatrixXd B(4, 2), C(3, 4);
  B << 1, 0, 0.5, 1, -1, 0.3, 0, 2;
  C << 1, 0, 1, 0, 0, 1, 0, -1, 0.5, 0.5, 0, 0;
  const HinfNorm h = discrete_hinf_norm(A, B, C);
  double dense = 0.0;
  const int n = 200000;
  for (int i = 0; i <= n; ++i) dense = std::max(dense, frequency_gain(A, B, C, M_PI * i / n));
  // the sweep is a lower bound; the refined peak may only exceed it by the
  // gain's variation between sweep points
  EXPECT_GE(h.norm, dense * (1.0 - 1e-12));
  EXPECT_LE(h.norm, dense * (1.0 + 1e-6));
  EXPECT_NEAR(frequency_gain(A, B, C, h.frequency), h.norm, 1e-12 * h.norm);
}

TEST(HinfNormTest, UnstableSystemHasInfiniteNorm) {
  EXPECT_TRUE(std::isinf(discrete_hinf_norm(scalar(1.01), scalar(1.0)).norm));
  EXPECT_TRUE(
      std::isinf(discrete_hinf_norm(damped_rotation(1.0, 0.3), MatrixXd::Identity(2, 2)).norm));
}

TEST(HinfNormTest, SpectralRadius) {
  EXPECT_NEAR(spectral_radius(damped_rotation(0.8, 1.2)), 0.8, 1e-12);
  MatrixXd A(2, 2);
  A << 0.5, 10.0, 0.0, -0.6;  // triangular: eigenvalues on the diagonal
  EXPECT_NEAR(spectral_radius(A), 0.6, 1e-12);
}

TEST(HinfNormTest, MismatchedSizesThrow) {
  EXPECT_THROW(discrete_hinf_norm(MatrixXd::Identity(2, 2), MatrixXd::Ones(3, 1)),
               std::invalid_argument);
  EXPECT_THROW(spectral_radius(MatrixXd::Ones(2, 3)), std::invalid_argument);
}

}  // namespace
}  // namespace auvdive
