// The LQG reference bound's solvers against closed forms: scalar Riccati
// equations, the scalar cheap-control LQG variance, a Lyapunov equation by
// Kronecker products, the shaping filter's fit and sampling, and the
// rate- and deflection-limited bound against a closed form and a
// brute-force search over static gains.
#include "controllers/dive_model/lqg_bound.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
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

// A scalar plant x+ = a x + b u + n measured (almost) exactly, as an
// LqgProblem: the LQG controller is then a static state feedback.
LqgProblem exact_scalar_plant(double a, double b, double W) {
  LqgProblem p;
  p.A = scalar(a);
  p.B = scalar(b);
  p.G = scalar(1);
  p.W = scalar(W);
  p.C = scalar(1);
  p.V = scalar(1e-14);
  p.Cz = Eigen::RowVectorXd::Constant(1, 1.0);
  return p;
}

// Deflection limit only (the rate cap far away): u = -k x with
// E x^2 = W / (1 - (a - b k)^2) and E u^2 = k^2 E x^2 = c on the boundary,
// a quadratic in k: (c b^2 + W) k^2 - 2 c a b k - c (1 - a^2) = 0, so the
// least E x^2 within E u^2 <= c is c / k^2 at its positive root.
TEST(SolveRateLimitedLqg, DeflectionCapOfAScalarPlantEqualsTheClosedForm) {
  const double a = 0.9, b = 0.5, W = 0.1, c = 0.05;
  const double k =
      (c * a * b + std::sqrt(c * c * a * a * b * b + (c * b * b + W) * c * (1 - a * a))) /
      (c * b * b + W);
  const double expected = c / (k * k);
  VarianceCaps caps;
  caps.input_cap = Eigen::VectorXd::Constant(1, c);
  caps.step_cap = Eigen::VectorXd::Constant(1, 1.0);
  const ConstrainedLqgSolution s = solve_rate_limited_lqg(exact_scalar_plant(a, b, W), caps);
  ASSERT_TRUE(s.converged);
  EXPECT_GT(s.mu(0), kMultiplierFloor);
  EXPECT_NEAR(s.lqg.input_variance(0), c, 1e-6 * c);
  EXPECT_NEAR(s.bound_variance, expected, 1e-6 * expected);
  EXPECT_NEAR(s.lqg.output_variance, expected, 1e-6 * expected);
  // the unconstrained optimum u = -(a/b) x (E x^2 = W) is out of reach
  EXPECT_GT(expected, 1.5 * W);
}

// The stationary covariance of [x; u(k-1)] under du = -k1 x - k2 u(k-1)
// (exact state): x+ = (a - b k1) x + b (1 - k2) up + n, up+ = -k1 x + (1 - k2) up,
// by Kronecker products (no Riccati or doubling); +inf if unstable.
struct GainLoop {
  double x2, du2;
};
GainLoop gain_loop(double a, double b, double W, double k1, double k2) {
  Eigen::Matrix2d F;
  F << a - b * k1, b * (1 - k2), -k1, 1 - k2;
  const double inf = std::numeric_limits<double>::infinity();
  if (!(F.eigenvalues().cwiseAbs().maxCoeff() < 1.0)) return {inf, inf};
  Eigen::Matrix4d K;
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j) K.block<2, 2>(2 * i, 2 * j) = F(i, j) * F;
  const Eigen::Vector4d q(W, 0, 0, 0);
  const Eigen::Vector4d s = (Eigen::Matrix4d::Identity() - K).lu().solve(q);
  const Eigen::Matrix2d S = Eigen::Map<const Eigen::Matrix2d>(s.data());
  const Eigen::Vector2d g(-k1, -k2);
  return {S(0, 0), g.dot(S * g)};
}

// The minimum of f on [lo, hi] by golden sections (f unimodal there).
double golden_min(const std::function<double(double)>& f, double lo, double hi, double* at) {
  const double g = (std::sqrt(5.0) - 1.0) / 2.0;
  double x1 = hi - g * (hi - lo), x2 = lo + g * (hi - lo);
  double f1 = f(x1), f2 = f(x2);
  while (hi - lo > 1e-9) {
    if (f1 < f2) {
      hi = x2;
      x2 = x1;
      f2 = f1;
      x1 = hi - g * (hi - lo);
      f1 = f(x1);
    } else {
      lo = x1;
      x1 = x2;
      f1 = f2;
      x2 = lo + g * (hi - lo);
      f2 = f(x2);
    }
  }
  *at = 0.5 * (lo + hi);
  return f(*at);
}

// Rate limit only: with the state known the optimum is a static gain on
// [x; u(k-1)]. The brute force: for a weight w, the gains minimizing
// E x^2 + w E du^2 by nested golden sections over (k1, k2) on closed-loop
// covariances from Kronecker products; w by bisection until E du^2 = c.
// The least E x^2 within E du^2 <= c is that E x^2.
TEST(SolveRateLimitedLqg, RateCapOfAScalarPlantEqualsABruteForceSearchOverGains) {
  const double a = 0.95, b = 0.2, W = 0.05, c = 0.01;
  auto best = [&](double w, GainLoop* loop, double* k1, double* k2) {
    auto cost = [&](double g1, double g2) {
      const GainLoop l = gain_loop(a, b, W, g1, g2);
      return l.x2 + w * l.du2;
    };
    auto inner = [&](double g1) {
      double at;
      return golden_min([&](double g2) { return cost(g1, g2); }, -0.5, 1.5, &at);
    };
    golden_min(inner, -0.5, 2.5, k1);
    golden_min([&](double g2) { return cost(*k1, g2); }, -0.5, 1.5, k2);
    *loop = gain_loop(a, b, W, *k1, *k2);
  };
  double lo = std::log(1e-6), hi = std::log(1e6);
  GainLoop loop{};
  double k1 = 0, k2 = 0;
  while (hi - lo > 1e-10) {
    const double mid = 0.5 * (lo + hi);
    best(std::exp(mid), &loop, &k1, &k2);
    (loop.du2 > c ? lo : hi) = mid;
  }
  best(std::exp(hi), &loop, &k1, &k2);
  ASSERT_NEAR(loop.du2, c, 1e-6 * c);

  VarianceCaps caps;
  caps.input_cap = Eigen::VectorXd::Constant(1, std::numeric_limits<double>::infinity());
  caps.step_cap = Eigen::VectorXd::Constant(1, c);
  const ConstrainedLqgSolution s = solve_rate_limited_lqg(exact_scalar_plant(a, b, W), caps);
  ASSERT_TRUE(s.converged);
  EXPECT_EQ(s.mu(0), 0);
  EXPECT_NEAR(s.lqg.step_variance(0), c, 1e-6 * c);
  EXPECT_NEAR(s.lambda(0), std::exp(hi), 1e-4 * std::exp(hi));
  EXPECT_NEAR(s.lqg.K(0, 0), k1, 1e-4) << "x gain";
  EXPECT_NEAR(s.lqg.K(0, 1), k2, 1e-4) << "u(k-1) gain";
  EXPECT_NEAR(s.bound_variance, loop.x2, 1e-6 * loop.x2);
}

// Two inputs, noisy measurements, a deflection and a rate cap each: at the
// solution every constraint holds with equality or is slack with a zero
// multiplier, and the solution maximizes the dual (other multipliers give
// a lower dual value; a controller meeting the caps with slack does worse).
TEST(SolveRateLimitedLqg, TwoInputsMeetTheKktConditionsAtTheDualOptimum) {
  LqgProblem p;
  p.A.resize(3, 3);
  p.A << 1, 0.1, 0, 0, 0.95, 0.1, 0, 0, 0.9;
  p.B.resize(3, 2);
  p.B << 0, 0, 0.1, 0.02, 0, 0.1;
  p.G = MatrixXd::Identity(3, 3);
  p.W = Eigen::Vector3d(1e-4, 1e-3, 1e-3).asDiagonal();
  p.C.resize(2, 3);
  p.C << 1, 0, 0, 0, 1, 0;
  p.V = Eigen::Vector2d(1e-4, 1e-4).asDiagonal();
  p.Cz = Eigen::RowVector3d(1, 0, 0);
  VarianceCaps caps;
  caps.input_cap = Eigen::Vector2d(0.04, 1.0);
  caps.step_cap = Eigen::Vector2d(4e-3, 1e-3);
  const ConstrainedLqgSolution s = solve_rate_limited_lqg(p, caps);
  ASSERT_TRUE(s.converged);
  // the caps chosen so that the first input's deflection binds, the second's does not
  EXPECT_GT(s.mu(0), kMultiplierFloor);
  EXPECT_EQ(s.mu(1), kMultiplierFloor);
  EXPECT_NEAR(s.lqg.input_variance(0), caps.input_cap(0), 1e-6 * caps.input_cap(0));
  EXPECT_LT(s.lqg.input_variance(1), caps.input_cap(1));
  for (int i = 0; i < 2; ++i) {
    EXPECT_GT(s.lambda(i), 0);
    EXPECT_NEAR(s.lqg.step_variance(i), caps.step_cap(i), 1e-6 * caps.step_cap(i)) << "rate " << i;
  }
  // the state's u(k-1) is the last input: its variance is E u^2
  const Eigen::Index n = 3;
  for (int i = 0; i < 2; ++i) {
    EXPECT_NEAR(s.lqg.covariance(2 * n + i, 2 * n + i), s.lqg.input_variance(i),
                1e-9 * s.lqg.input_variance(i));
  }
  EXPECT_NEAR(s.bound_variance, s.lqg.output_variance, 1e-5 * s.lqg.output_variance);
  auto dual = [&](const Eigen::Vector2d& mu, const Eigen::Vector2d& lambda) {
    const RateLqgSolution l = solve_rate_lqg(p, mu, lambda);
    return l.output_variance + mu.dot(l.input_variance - caps.input_cap) +
           lambda.dot(l.step_variance - caps.step_cap);
  };
  const Eigen::Vector2d mu = s.mu, lambda = s.lambda;
  for (double f : {0.7, 1.3}) {
    for (int i = 0; i < 2; ++i) {
      Eigen::Vector2d m2 = mu, l2 = lambda;
      m2(i) = i == 1 ? 0.1 * mu(0) * (f - 0.6) : mu(i) * f;  // mu(1) at the floor: only up
      l2(i) *= f;
      EXPECT_LT(dual(m2, lambda), s.bound_variance) << "mu " << i << " x " << f;
      EXPECT_LT(dual(mu, l2), s.bound_variance) << "lambda " << i << " x " << f;
    }
  }
  // a controller within the caps (heavier weights: every constraint slack) does worse
  const RateLqgSolution heavy =
      solve_rate_lqg(p, 3.0 * mu + Eigen::Vector2d(0, 1e-4), 3.0 * lambda);
  ASSERT_TRUE((heavy.input_variance.array() < caps.input_cap.array()).all());
  ASSERT_TRUE((heavy.step_variance.array() < caps.step_cap.array()).all());
  EXPECT_GT(heavy.output_variance, s.bound_variance);
}

}  // namespace
}  // namespace auvdive
