#include "controllers/mpc/active_set.h"

#include <gtest/gtest.h>

#include <cmath>

#include "tests/mpc/qp_fixtures.h"

namespace auvdive {
namespace {

// A diagonal QP with box bounds has the clamped unconstrained minimum as
// its solution, and multipliers d_i |c_i - clamp(c_i)|.
TEST(ActiveSet, BoxConstrainedDiagonalQpIsTheClampedMinimum) {
  const int n = 4;
  Eigen::VectorXd d(n), c(n), lo(n), hi(n);
  d << 1.0, 2.0, 0.5, 3.0;
  c << 2.0, -3.0, 0.2, 0.9;  // minimum of sum d_i/2 (x_i - c_i)^2
  lo << -1.0, -1.0, -1.0, -1.0;
  hi << 1.0, 1.0, 1.0, 1.0;
  Eigen::MatrixXd E = d.asDiagonal();
  Eigen::VectorXd F = -d.cwiseProduct(c);
  Eigen::MatrixXd M(2 * n, n);
  M.setZero();
  Eigen::VectorXd gamma(2 * n);
  for (int i = 0; i < n; ++i) {
    M(2 * i, i) = 1.0;
    gamma[2 * i] = hi[i];
    M(2 * i + 1, i) = -1.0;
    gamma[2 * i + 1] = -lo[i];
  }
  ActiveSetSolver solver;
  QpResult r;
  solver.solve({E, F, M, gamma}, &r);
  ASSERT_EQ(r.status, QpStatus::kOptimal);
  for (int i = 0; i < n; ++i) {
    const double x = std::clamp(c[i], lo[i], hi[i]);
    EXPECT_NEAR(r.x[i], x, 1e-14);
    EXPECT_NEAR(r.multipliers[2 * i] + r.multipliers[2 * i + 1], d[i] * std::abs(c[i] - x), 1e-13);
  }
  EXPECT_EQ(r.iterations, 2);  // x1 and x2 are clamped, one addition each
}

TEST(ActiveSet, KktHoldsOnRandomQps) {
  std::mt19937 rng(2024);
  for (int trial = 0; trial < 300; ++trial) {
    const int n = 1 + trial % 8;
    const int m = (trial * 7) % 60;
    const testing::OwnedQp q = testing::random_feasible_qp(rng, n, m, 0.4);
    ActiveSetSolver solver;
    QpResult r;
    solver.solve(q.view(), &r);
    ASSERT_EQ(r.status, QpStatus::kOptimal) << "trial " << trial;
    testing::expect_kkt(q.view(), r, 1e-9);
    if (m > 0) {
      EXPECT_LE(r.max_violation, 1e-9 * (1 + q.gamma.cwiseAbs().maxCoeff()));
    }
  }
}

// More active constraints than variables, and the same constraint twice.
TEST(ActiveSet, DegenerateVertexWithDuplicateRows) {
  Eigen::MatrixXd E = Eigen::MatrixXd::Identity(2, 2);
  Eigen::VectorXd F(2);
  F << -2, -2;  // minimum at (2, 2)
  Eigen::MatrixXd M(5, 2);
  M << 1, 0,  //
      0, 1,   //
      1, 1,   // passes through the vertex (1, 1) too
      1, 0,   // duplicate of row 0
      2, 2;   // multiple of row 2
  Eigen::VectorXd gamma(5);
  gamma << 1, 1, 2, 1, 4;
  ActiveSetSolver solver;
  QpResult r;
  solver.solve({E, F, M, gamma}, &r);
  ASSERT_EQ(r.status, QpStatus::kOptimal);
  EXPECT_NEAR(r.x[0], 1.0, 1e-12);
  EXPECT_NEAR(r.x[1], 1.0, 1e-12);
  testing::expect_kkt({E, F, M, gamma}, r, 1e-12);
}

TEST(ActiveSet, ContradictoryBoundsAreInfeasibleWithAFiniteAnswer) {
  // x1 <= -1 and x1 >= 1.
  Eigen::MatrixXd E = Eigen::MatrixXd::Identity(2, 2);
  Eigen::VectorXd F = Eigen::VectorXd::Zero(2);
  Eigen::MatrixXd M(2, 2);
  M << 1, 0, -1, 0;
  Eigen::VectorXd gamma(2);
  gamma << -1, -1;
  ActiveSetSolver solver;
  QpResult r;
  solver.solve({E, F, M, gamma}, &r);
  EXPECT_EQ(r.status, QpStatus::kInfeasible);
  ASSERT_TRUE(r.x.allFinite());
  ASSERT_TRUE(r.multipliers.allFinite());
  // Whatever x is, one of the two rows is violated by at least 1.
  EXPECT_GE(r.max_violation, 1.0 - 1e-12);
  EXPECT_DOUBLE_EQ(r.max_violation, max_constraint_violation({E, F, M, gamma}, r.x));
}

TEST(ActiveSet, RandomInfeasibleQpsAreDetected) {
  std::mt19937 rng(7);
  std::normal_distribution<double> normal;
  for (int trial = 0; trial < 50; ++trial) {
    testing::OwnedQp q = testing::random_feasible_qp(rng, 4, 10);
    // Add a'x <= -1 and -a'x <= -1 for a random a.
    q.M.conservativeResize(12, 4);
    q.gamma.conservativeResize(12);
    for (int j = 0; j < 4; ++j) q.M(10, j) = normal(rng);
    q.M.row(11) = -q.M.row(10);
    q.gamma[10] = q.gamma[11] = -1.0;
    ActiveSetSolver solver;
    QpResult r;
    solver.solve(q.view(), &r);
    EXPECT_EQ(r.status, QpStatus::kInfeasible) << "trial " << trial;
    EXPECT_TRUE(r.x.allFinite());
    EXPECT_GT(r.max_violation, 0.0);
  }
}

TEST(ActiveSet, ZeroRowsAreIgnoredWhenTheyHoldAndInfeasibleWhenNot) {
  Eigen::MatrixXd E = Eigen::MatrixXd::Identity(2, 2);
  Eigen::VectorXd F(2);
  F << -1, 0;
  Eigen::MatrixXd M(2, 2);
  M << 0, 0, 1, 0;
  Eigen::VectorXd gamma(2);
  gamma << 0.5, 0.25;
  ActiveSetSolver solver;
  QpResult r;
  solver.solve({E, F, M, gamma}, &r);
  EXPECT_EQ(r.status, QpStatus::kOptimal);
  EXPECT_NEAR(r.x[0], 0.25, 1e-15);
  gamma[0] = -0.5;  // 0 <= -0.5
  solver.solve({E, F, M, gamma}, &r);
  EXPECT_EQ(r.status, QpStatus::kInfeasible);
  EXPECT_TRUE(r.x.allFinite());
  EXPECT_NEAR(r.max_violation, 0.5, 1e-15);
}

TEST(ActiveSet, IterationCapGivesApproximateWithTheTrueViolation) {
  std::mt19937 rng(5);
  const testing::OwnedQp q = testing::random_feasible_qp(rng, 6, 40, 0.5);
  ActiveSetSolver exact;
  QpResult full;
  exact.solve(q.view(), &full);
  ASSERT_EQ(full.status, QpStatus::kOptimal);
  ASSERT_GE(full.iterations, 2);
  ActiveSetSettings capped_settings;
  capped_settings.max_iterations = 1;
  ActiveSetSolver capped(capped_settings);
  QpResult r;
  capped.solve(q.view(), &r);
  EXPECT_EQ(r.status, QpStatus::kApproximate);
  EXPECT_DOUBLE_EQ(r.max_violation, max_constraint_violation(q.view(), r.x));
}

TEST(ActiveSet, KktHoldsOnTheClosedLoopQps) {
  const auto& qps = testing::closed_loop_qps();
  ASSERT_GT(qps.size(), 100u);
  ActiveSetSolver solver;
  QpResult r;
  for (size_t i = 0; i < qps.size(); ++i) {
    solver.solve(qps[i].view(), &r);
    ASSERT_EQ(r.status, QpStatus::kOptimal) << "QP " << i;
    testing::expect_kkt(qps[i].view(), r, 1e-9);
  }
}

// testing::one_soft_row_qp: the row holds while rho >= 1, gives way below.
TEST(ActiveSet, OneSoftRowHoldsOrGivesWayAtItsPenalty) {
  for (double rho : {0.25, 0.5, 0.999, 1.5, 10.0}) {
    const testing::OwnedQp q = testing::one_soft_row_qp(rho);
    const QpProblem p = q.view();
    QpResult r;
    ActiveSetSolver().solve(p, &r);
    ASSERT_EQ(r.status, QpStatus::kOptimal);
    EXPECT_NEAR(r.x[0], rho >= 1.0 ? 1.0 : 2.0 - rho, 1e-14) << rho;
    EXPECT_NEAR(r.multipliers[0], std::min(rho, 1.0), 1e-14) << rho;
    EXPECT_NEAR(r.soft_violation, std::max(0.0, 1.0 - rho), 1e-14);
    EXPECT_EQ(r.max_violation, 0.0);  // no hard rows
    testing::expect_kkt(p, r, 1e-12);
  }
}

TEST(ActiveSet, KktHoldsOnRandomQpsWithSoftRows) {
  std::mt19937 rng(31);
  int gave_way = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const int n = 1 + trial % 6;
    const int m = 4 + (trial * 7) % 40;
    const double rho = trial % 3 == 0 ? 0.1 : (trial % 3 == 1 ? 1.0 : 100.0);
    const testing::OwnedQp q = testing::random_soft_qp(rng, n, m, m / 3, rho, 2.0);
    QpResult r;
    ActiveSetSolver().solve(q.view(), &r);
    ASSERT_EQ(r.status, QpStatus::kOptimal) << "trial " << trial;
    testing::expect_kkt(q.view(), r, 1e-9);
    if (r.soft_violation > 1e-9) ++gave_way;
  }
  EXPECT_GT(gave_way, 50);  // the penalty was exercised, not just the hard case
}

// The exact penalty: with rho above the hard problem's largest multiplier
// the soft solution is the hard one; soft rows that no x can meet (here a
// pair that contradicts) only cost rho, they never make the problem infeasible.
TEST(ActiveSet, ExactPenaltyGivesTheHardSolutionAndSoftRowsNeverMakeItInfeasible) {
  std::mt19937 rng(41);
  for (int trial = 0; trial < 100; ++trial) {
    testing::OwnedQp q = testing::random_feasible_qp(rng, 4, 20, 0.3);
    QpResult hard, soft;
    ActiveSetSolver().solve(q.view(), &hard);
    ASSERT_EQ(hard.status, QpStatus::kOptimal);
    q.soft_begin = 5;
    q.soft_end = 20;
    q.soft_penalty = 2.0 * hard.multipliers.maxCoeff() + 1.0;
    ActiveSetSolver().solve(q.view(), &soft);
    ASSERT_EQ(soft.status, QpStatus::kOptimal);
    EXPECT_LE((soft.x - hard.x).cwiseAbs().maxCoeff(), 1e-9 * (1 + hard.x.cwiseAbs().maxCoeff()));
    EXPECT_LE(soft.soft_violation, 1e-9 * (1 + q.gamma.cwiseAbs().maxCoeff()));
    // Now two soft rows that contradict each other.
    q.M.row(6) = -q.M.row(5);
    q.gamma[5] = q.gamma[6] = -1.0;
    ActiveSetSolver().solve(q.view(), &soft);
    EXPECT_EQ(soft.status, QpStatus::kOptimal);
    EXPECT_GE(soft.soft_violation, 1.0 - 1e-9);  // a'x <= -1 and a'x >= 1
    testing::expect_kkt(q.view(), soft, 1e-9);
  }
}

TEST(ActiveSet, RejectsBadSettings) {
  ActiveSetSettings s;
  s.max_iterations = 0;
  EXPECT_THROW(ActiveSetSolver{s}, std::invalid_argument);
  s.max_iterations = 10;
  s.feasibility_tolerance = 0.0;
  EXPECT_THROW(ActiveSetSolver{s}, std::invalid_argument);
}

}  // namespace
}  // namespace auvdive
