#include "controllers/mpc/hildreth.h"

#include <gtest/gtest.h>

#include <cmath>

#include "controllers/mpc/active_set.h"
#include "tests/mpc/qp_fixtures.h"

namespace auvdive {
namespace {

// Hildreth with a cap high enough for the random QPs to converge.
HildrethSettings patient() {
  HildrethSettings s;
  s.max_iterations = 20000;
  s.tolerance = 1e-10;
  return s;
}

// Relative distance between two solutions.
double distance(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  return (a - b).cwiseAbs().maxCoeff() / (1.0 + b.cwiseAbs().maxCoeff());
}

TEST(Hildreth, OneConstraintIsSolvedInOneSweepPlusTheCheck) {
  // min 1/2 |x|^2 - x1 - x2 s.t. x1 + x2 <= 1: x = (0.5, 0.5), lambda = 0.5.
  Eigen::MatrixXd E = Eigen::MatrixXd::Identity(2, 2);
  Eigen::VectorXd F(2), gamma(1);
  F << -1, -1;
  Eigen::MatrixXd M(1, 2);
  M << 1, 1;
  gamma << 1;
  HildrethSolver solver;
  QpResult r;
  solver.solve({E, F, M, gamma}, &r);
  ASSERT_EQ(r.status, QpStatus::kOptimal);
  EXPECT_NEAR(r.x[0], 0.5, 1e-15);
  EXPECT_NEAR(r.x[1], 0.5, 1e-15);
  EXPECT_NEAR(r.multipliers[0], 0.5, 1e-15);
  EXPECT_LE(r.iterations, 3);
}

TEST(Hildreth, KktHoldsAndMatchesActiveSetOnRandomQps) {
  std::mt19937 rng(99);
  int converged = 0;
  const int trials = 200;
  for (int trial = 0; trial < trials; ++trial) {
    const int n = 1 + trial % 6;
    const int m = (trial * 5) % 30;
    const testing::OwnedQp q = testing::random_feasible_qp(rng, n, m, 0.2);
    QpResult exact, r;
    ActiveSetSolver().solve(q.view(), &exact);
    ASSERT_EQ(exact.status, QpStatus::kOptimal);
    HildrethSolver(patient()).solve(q.view(), &r);
    ASSERT_TRUE(r.x.allFinite());
    if (r.status != QpStatus::kOptimal) {
      // Honest when it stops early: the reported violation is the true one.
      EXPECT_EQ(r.status, QpStatus::kApproximate);
      EXPECT_DOUBLE_EQ(r.max_violation, max_constraint_violation(q.view(), r.x));
      continue;
    }
    ++converged;
    testing::expect_kkt(q.view(), r, 1e-6);
    EXPECT_LE(distance(r.x, exact.x), 1e-6) << "trial " << trial;
  }
  // Dual coordinate descent converges on most of these (it is only linear).
  EXPECT_GE(converged, trials * 8 / 10);
}

TEST(Hildreth, MatchesActiveSetOnTheClosedLoopQpsWhenItConverges) {
  const auto& qps = testing::closed_loop_qps();
  ASSERT_GT(qps.size(), 100u);
  HildrethSettings settings;  // the controller's defaults: 200 sweeps, 1e-8
  HildrethSolver hildreth(settings);
  ActiveSetSolver active_set;
  int converged = 0;
  for (size_t i = 0; i < qps.size(); ++i) {
    QpResult exact, r;
    active_set.solve(qps[i].view(), &exact);
    hildreth.solve(qps[i].view(), &r);
    ASSERT_TRUE(r.x.allFinite());
    if (r.status == QpStatus::kApproximate) {
      EXPECT_EQ(r.iterations, settings.max_iterations);
      EXPECT_DOUBLE_EQ(r.max_violation, max_constraint_violation(qps[i].view(), r.x));
      continue;
    }
    ASSERT_EQ(r.status, QpStatus::kOptimal);
    ++converged;
    testing::expect_kkt(qps[i].view(), r, 1e-6);
    // The moves (the first four entries) in radians.
    EXPECT_LE((r.x.head(4) - exact.x.head(4)).cwiseAbs().maxCoeff(), 1e-5) << "QP " << i;
  }
  EXPECT_GE(converged, static_cast<int>(qps.size()) * 3 / 4);
}

TEST(Hildreth, ContradictoryBoundsGiveApproximateWithTheViolationNeverNan) {
  // x1 <= -1 and x1 >= 1: the dual is unbounded, so the sweeps run to the cap.
  Eigen::MatrixXd E = Eigen::MatrixXd::Identity(2, 2);
  Eigen::VectorXd F = Eigen::VectorXd::Zero(2);
  Eigen::MatrixXd M(2, 2);
  M << 1, 0, -1, 0;
  Eigen::VectorXd gamma(2);
  gamma << -1, -1;
  HildrethSolver solver;
  QpResult r;
  solver.solve({E, F, M, gamma}, &r);
  EXPECT_EQ(r.status, QpStatus::kApproximate);
  EXPECT_EQ(r.iterations, HildrethSettings{}.max_iterations);
  ASSERT_TRUE(r.x.allFinite());
  ASSERT_TRUE(r.multipliers.allFinite());
  EXPECT_GE(r.max_violation, 1.0 - 1e-12);
  EXPECT_DOUBLE_EQ(r.max_violation, max_constraint_violation({E, F, M, gamma}, r.x));
}

TEST(Hildreth, ZeroRowsAreSkippedAndInfeasibleWhenTheirBoundFails) {
  Eigen::MatrixXd E = Eigen::MatrixXd::Identity(2, 2);
  Eigen::VectorXd F(2);
  F << -1, 0;
  Eigen::MatrixXd M(2, 2);
  M << 0, 0, 1, 0;
  Eigen::VectorXd gamma(2);
  gamma << 0.5, 0.25;
  HildrethSolver solver;
  QpResult r;
  solver.solve({E, F, M, gamma}, &r);
  EXPECT_EQ(r.status, QpStatus::kOptimal);
  EXPECT_NEAR(r.x[0], 0.25, 1e-15);
  EXPECT_EQ(r.multipliers[0], 0.0);
  gamma[0] = -0.5;
  solver.solve({E, F, M, gamma}, &r);
  EXPECT_EQ(r.status, QpStatus::kInfeasible);
  EXPECT_TRUE(r.x.allFinite());
  EXPECT_NEAR(r.max_violation, 0.5, 1e-15);
}

TEST(Hildreth, CapOfOneSweepIsReportedHonestly) {
  const auto& qps = testing::closed_loop_qps();
  HildrethSettings one;
  one.max_iterations = 1;
  one.polish = false;  // the sweeps alone
  HildrethSolver solver(one);
  int approximate = 0;
  for (const auto& q : qps) {
    QpResult r;
    solver.solve(q.view(), &r);
    EXPECT_EQ(r.iterations, 1);
    EXPECT_DOUBLE_EQ(r.max_violation, max_constraint_violation(q.view(), r.x));
    if (r.status == QpStatus::kApproximate) ++approximate;
  }
  EXPECT_GT(approximate, 0);
}

TEST(Hildreth, WarmStartFromTheOptimumConvergesAtOnce) {
  std::mt19937 rng(17);
  const testing::OwnedQp q = testing::random_feasible_qp(rng, 5, 25, 0.3);
  QpResult exact;
  ActiveSetSolver().solve(q.view(), &exact);
  QpProblem p = q.view();
  p.dual_start = &exact.multipliers;
  QpResult r;
  HildrethSolver().solve(p, &r);
  EXPECT_EQ(r.status, QpStatus::kOptimal);
  EXPECT_EQ(r.iterations, 1);
  EXPECT_LE(distance(r.x, exact.x), 1e-9);
  // A start of the wrong size is ignored.
  Eigen::VectorXd wrong = Eigen::VectorXd::Ones(3);
  p.dual_start = &wrong;
  HildrethSolver(patient()).solve(p, &r);
  EXPECT_EQ(r.status, QpStatus::kOptimal);
  EXPECT_LE(distance(r.x, exact.x), 1e-6);
}

TEST(Hildreth, OneSoftRowHoldsOrGivesWayAtItsPenalty) {
  for (double rho : {0.25, 0.5, 1.5, 10.0}) {
    const testing::OwnedQp q = testing::one_soft_row_qp(rho);
    const QpProblem p = q.view();
    QpResult r;
    HildrethSolver().solve(p, &r);
    ASSERT_EQ(r.status, QpStatus::kOptimal);
    EXPECT_NEAR(r.x[0], rho >= 1.0 ? 1.0 : 2.0 - rho, 1e-14) << rho;
    EXPECT_NEAR(r.multipliers[0], std::min(rho, 1.0), 1e-14) << rho;
  }
}

TEST(Hildreth, MatchesActiveSetOnRandomQpsWithSoftRows) {
  std::mt19937 rng(31);
  int converged = 0;
  const int trials = 200;
  for (int trial = 0; trial < trials; ++trial) {
    const int n = 1 + trial % 5;
    const int m = 4 + (trial * 7) % 24;
    const double rho = trial % 3 == 0 ? 0.1 : (trial % 3 == 1 ? 1.0 : 100.0);
    const testing::OwnedQp q = testing::random_soft_qp(rng, n, m, m / 3, rho, 2.0);
    QpResult exact, r;
    ActiveSetSolver().solve(q.view(), &exact);
    ASSERT_EQ(exact.status, QpStatus::kOptimal);
    HildrethSolver(patient()).solve(q.view(), &r);
    ASSERT_TRUE(r.x.allFinite());
    if (r.status != QpStatus::kOptimal) continue;
    ++converged;
    testing::expect_kkt(q.view(), r, 1e-6);
    EXPECT_LE(distance(r.x, exact.x), 1e-6) << "trial " << trial;
  }
  EXPECT_GE(converged, trials * 3 / 4);
}

TEST(Hildreth, RejectsBadSettings) {
  HildrethSettings s;
  s.max_iterations = 0;
  EXPECT_THROW(HildrethSolver{s}, std::invalid_argument);
  s.max_iterations = 10;
  s.tolerance = -1.0;
  EXPECT_THROW(HildrethSolver{s}, std::invalid_argument);
}

}  // namespace
}  // namespace auvdive
