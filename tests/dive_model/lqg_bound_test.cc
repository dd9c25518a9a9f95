// The LQG reference bound's solvers against closed forms: scalar Riccati
// equations, the scalar cheap-control LQG variance, a Lyapunov equation by
// Kronecker products, and the shaping filter's fit and sampling.
#include "controllers/dive_model/lqg_bound.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace auvdive {
namespace {

using Eigen::MatrixXd;

MatrixXd scalar(double v) {
  return MatrixXd::Constant(1, 1, v);
}

// The positive root of the scalar control DARE b^2 X^2 + (r(1-a^2) - q b^2) X - q r = 0.
double scalar_dare(double a, double b, double q, double r) {
  const double p = r * (1 - a * a) - q * b * b;
  return (-p + std::sqrt(p * p + 4 * b * b * q * r)) / (2 * b * b);
}

TEST(SolveDare, ScalarEqualsTheClosedForm) {
  for (double a : {0.5, 1.0, 1.7}) {
    const RiccatiSolution s = solve_dare(scalar(a), scalar(0.4), scalar(2.0), scalar(0.3));
    EXPECT_NEAR(s.X(0, 0), scalar_dare(a, 0.4, 2.0, 0.3), 1e-10 * scalar_dare(a, 0.4, 2.0, 0.3))
        << "a = " << a;
    EXPECT_LT(s.residual, 1e-10);
  }
}

TEST(SolveDare, RefusesAnUnstabilizablePair) {
  // an unstable mode the input cannot reach
  MatrixXd A(2, 2), B(2, 1);
  A << 1.5, 0, 0, 0.5;
  B << 0, 1;
  EXPECT_THROW(solve_dare(A, B, MatrixXd::Identity(2, 2), scalar(1.0)), std::runtime_error);
}

TEST(SolveDiscreteLyapunov, EqualsTheKroneckerSolution) {
  MatrixXd A(2, 2), Q(2, 2);
  A << 0.9, 0.3, -0.2, 0.7;
  Q << 2.0, 0.5, 0.5, 1.0;
  const MatrixXd S = solve_discrete_lyapunov(A, Q);
  // vec(S) = (I - A kron A)^-1 vec(Q)
  MatrixXd K(4, 4);
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j) K.block(2 * i, 2 * j, 2, 2) = A(i, j) * A;
  const Eigen::VectorXd q = Eigen::Map<const Eigen::VectorXd>(Q.data(), 4);
  const Eigen::VectorXd s = (MatrixXd::Identity(4, 4) - K).lu().solve(q);
  for (int k = 0; k < 4; ++k) EXPECT_NEAR(S.data()[k], s(k), 1e-12);
  EXPECT_THROW(solve_discrete_lyapunov(scalar(1.01), scalar(1.0)), std::runtime_error);
}

// Scalar plant x+ = a x + b u + n, y = x + v. In the cheap-control limit
// u = -(a/b) xf, so x+ = a (x - xf) + n and E x^2 = a^2 Pf + W, with Pf
// the filtered error variance P V / (P + V) and P the positive root of
// the Kalman equation P = a^2 P V / (P + V) + W.
TEST(SolveLqg, CheapControlScalarEqualsTheClosedForm) {
  const double a = 1.2, b = 0.5, W = 0.3, V = 0.2;
  const double c = V * (1 - a * a) - W;
  const double P = (-c + std::sqrt(c * c + 4 * W * V)) / 2;
  const double expected = a * a * P * V / (P + V) + W;
  LqgProblem p;
  p.A = scalar(a);
  p.B = scalar(b);
  p.G = scalar(1);
  p.W = scalar(W);
  p.C = scalar(1);
  p.V = scalar(V);
  p.Cz = Eigen::RowVectorXd::Constant(1, 1.0);
  p.rho = 1e-10;
  const LqgSolution s = solve_lqg(p);
  EXPECT_NEAR(s.P(0, 0), P, 1e-10);
  EXPECT_NEAR(s.output_variance, expected, 1e-7 * expected);
  // a larger input weight costs output variance
  p.rho = 1.0;
  EXPECT_GT(solve_lqg(p).output_variance, expected * 1.01);
}

// With exact measurements the LQG loop is the LQR loop x+ = (a - b k) x + n:
// E x^2 = W / (1 - (a - b k)^2), k = a b X / (r + b^2 X).
TEST(SolveLqg, ExactMeasurementsGiveTheLqrVariance) {
  const double a = 0.95, b = 0.2, W = 0.05, r = 0.5;
  const double X = scalar_dare(a, b, 1.0, r);
  const double k = a * b * X / (r + b * b * X);
  const double expected = W / (1 - (a - b * k) * (a - b * k));
  LqgProblem p;
  p.A = scalar(a);
  p.B = scalar(b);
  p.G = scalar(1);
  p.W = scalar(W);
  p.C = scalar(1);
  p.V = scalar(1e-14);
  p.Cz = Eigen::RowVectorXd::Constant(1, 1.0);
  p.rho = r;
  const LqgSolution s = solve_lqg(p);
  EXPECT_NEAR(s.K(0, 0), k, 1e-10);
  EXPECT_NEAR(s.output_variance, expected, 1e-8 * expected);
  EXPECT_NEAR(s.input_variance, k * k * expected, 1e-8 * k * k * expected);
}

TEST(ShapingFilter, FitRecoversAFilterFromItsOwnSpectrum) {
  ShapingFilter truth;
  truth.omega0 = 0.8;
  truth.zeta = 0.23;
  truth.gain = 3.0;
  std::vector<double> w, d;
  // wide enough that the omega^-2 tail beyond holds under 0.1 % of the variance
  for (int i = 0; i <= 40000; ++i) {
    w.push_back(0.01 * i);
    d.push_back(truth.density(0.01 * i));
  }
  const ShapingFilter f = fit_shaping_filter(w, d);
  EXPECT_DOUBLE_EQ(f.omega0, 0.8);  // the grid holds the peak
  EXPECT_NEAR(f.zeta, 0.23, 1e-3);
  // the variance is the sampled spectrum's (rectangle rule), close to the true one
  EXPECT_NEAR(f.variance(), truth.variance(), 0.01 * truth.variance());
}

// The sampled filter's stationary output variance is the continuous one
// (Van Loan's integral against the closed-form variance).
TEST(ShapingFilter, SamplingKeepsTheVariance) {
  ShapingFilter f;
  f.omega0 = 0.7;
  f.zeta = 0.15;
  f.gain = 2.0;
  for (double Ts : {0.01, 0.1, 1.0}) {
    const SampledFilter s = sample_filter(f, Ts);
    const MatrixXd S = solve_discrete_lyapunov(s.Phi, s.Qd);
    EXPECT_NEAR((s.C * S * s.C.transpose())(0, 0), f.variance(), 1e-9 * f.variance())
        << "Ts = " << Ts;
  }
}

}  // namespace
}  // namespace auvdive
