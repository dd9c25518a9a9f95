#include "controllers/dive_model/dive_model.h"

#include <gtest/gtest.h>

#include <random>

namespace auvdive {
namespace {

// A model with every coefficient of the general g of Eq. 15 non-zero.
DiveModel general_model() {
  DiveModel m;
  m.g_coef << -0.0621, 0.013, 0.021,  //
      0.0002, -0.0003, -0.017;
  return m;
}

Matrix4 finite_difference_jacobian(const DiveModel& m, const Vector4& x) {
  Matrix4 J;
  const double h = 1e-7;
  for (int j = 0; j < 4; ++j) {
    Vector4 xp = x, xm = x;
    xp[j] += h;
    xm[j] -= h;
    J.col(j) = (m.g(xp) - m.g(xm)) / (2 * h);
  }
  return J;
}

TEST(DiveModel, JacobianMatchesFiniteDifferences) {
  const DiveModel m = general_model();
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> d(-1.0, 1.0);
  for (int trial = 0; trial < 50; ++trial) {
    const Vector4 x(d(rng), d(rng), 3 * d(rng), 0.1 * d(rng));
    EXPECT_TRUE(m.g_jacobian(x).isApprox(finite_difference_jacobian(m, x), 1e-6))
        << "at x = " << x.transpose();
  }
}

TEST(DiveModel, QuasiLpvFactorIsExact) {
  const DiveModel m = general_model();
  std::mt19937_64 rng(8);
  std::uniform_real_distribution<double> d(-2.0, 2.0);
  for (int trial = 0; trial < 50; ++trial) {
    const Vector4 x(d(rng), d(rng), d(rng), d(rng));
    EXPECT_TRUE((m.g_factor(x) * x).isApprox(m.g(x), 1e-14));
  }
}

TEST(DiveModel, LinearizationForms) {
  const DiveModel m = general_model();
  const Vector4 xl(0.3, -0.2, 1.0, 0.05);
  // Taylor: exact at the linearization point, first-order nearby
  const AffineStep t = m.linearize(xl, Linearization::kTaylor);
  EXPECT_TRUE((t.A * xl + t.c).isApprox(m.A * xl + m.g(xl), 1e-14));
  const Vector4 dx(1e-4, -2e-4, 0, 0);
  const Vector4 err = (t.A * (xl + dx) + t.c) - (m.A * (xl + dx) + m.g(xl + dx));
  EXPECT_LT(err.norm(), 1e-7);  // O(|dx|^2)
  // Paper: the Jacobian as the transition matrix, no offset. For g made of
  // x|x| terms alone, J x = 2 g(x): the nonlinear term counts twice.
  DiveModel sq = m;
  sq.g_coef.col(2).setZero();
  const AffineStep p = sq.linearize(xl, Linearization::kPaper);
  EXPECT_TRUE(p.c.isZero(0.0));
  EXPECT_TRUE(((p.A - sq.A) * xl).isApprox(2 * sq.g(xl), 1e-14));
  // Quasi-LPV: exact at the point, no offset
  const AffineStep q = m.linearize(xl, Linearization::kQuasiLpv);
  EXPECT_TRUE(q.c.isZero(0.0));
  EXPECT_TRUE((q.A * xl).isApprox(m.A * xl + m.g(xl), 1e-14));
}

}  // namespace
}  // namespace auvdive
