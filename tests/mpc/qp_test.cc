#include "controllers/mpc/qp.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "tests/mpc/qp_fixtures.h"

namespace auvdive {
namespace {

TEST(QpBackendName, NamesEachBackend) {
  EXPECT_STREQ(qp_backend_name(QpBackend::kActiveSet), "active-set");
  EXPECT_STREQ(qp_backend_name(QpBackend::kHildreth), "hildreth");
  EXPECT_STREQ(make_qp_solver(QpBackend::kActiveSet)->name(), "active-set");
  EXPECT_STREQ(make_qp_solver(QpBackend::kHildreth)->name(), "hildreth");
}

TEST(QpStatusName, NamesEveryStatus) {
  EXPECT_STREQ(qp_status_name(QpStatus::kOptimal), "optimal");
  EXPECT_STREQ(qp_status_name(QpStatus::kApproximate), "approximate");
  EXPECT_STREQ(qp_status_name(QpStatus::kInfeasible), "infeasible");
}

TEST(Cholesky, MatchesEigenAndRejectsIndefinite) {
  std::mt19937 rng(3);
  for (int n : {1, 2, 5, 9}) {
    const testing::OwnedQp q = testing::random_feasible_qp(rng, n, 1);
    Eigen::MatrixXd A = q.E;
    ASSERT_TRUE(cholesky_in_place(A));
    const Eigen::MatrixXd L = A.triangularView<Eigen::Lower>();
    EXPECT_LE((L * L.transpose() - q.E).cwiseAbs().maxCoeff(), 1e-12 * q.E.cwiseAbs().maxCoeff());
    const Eigen::MatrixXd L_eigen = q.E.llt().matrixL();
    EXPECT_LE((L - L_eigen).cwiseAbs().maxCoeff(), 1e-12 * L_eigen.cwiseAbs().maxCoeff());
  }
  Eigen::MatrixXd indefinite(2, 2);
  indefinite << 1, 2, 2, 1;  // eigenvalues 3 and -1
  EXPECT_FALSE(cholesky_in_place(indefinite));
  Eigen::MatrixXd nan_matrix = Eigen::MatrixXd::Identity(2, 2);
  nan_matrix(1, 1) = std::nan("");
  EXPECT_FALSE(cholesky_in_place(nan_matrix));
}

TEST(KktResiduals, ZeroAtAHandSolvedOptimum) {
  // min 1/2 |x|^2 - x1 - x2 s.t. x1 <= 0.5: x = (0.5, 1), lambda = 0.5.
  Eigen::MatrixXd E = Eigen::MatrixXd::Identity(2, 2);
  Eigen::VectorXd F(2), gamma(1);
  F << -1, -1;
  Eigen::MatrixXd M(1, 2);
  M << 1, 0;
  gamma << 0.5;
  const QpProblem p{E, F, M, gamma};
  QpResult r;
  r.x = Eigen::Vector2d(0.5, 1.0);
  r.multipliers = Eigen::VectorXd::Constant(1, 0.5);
  const KktResiduals k = kkt_residuals(p, r);
  EXPECT_DOUBLE_EQ(k.stationarity, 0.0);
  EXPECT_DOUBLE_EQ(k.primal, 0.0);
  EXPECT_DOUBLE_EQ(k.dual, 0.0);
  EXPECT_DOUBLE_EQ(k.complementarity, 0.0);
  // A wrong multiplier shows in stationarity, a wrong x in feasibility.
  r.multipliers[0] = -0.5;
  EXPECT_DOUBLE_EQ(kkt_residuals(p, r).stationarity, 1.0);
  EXPECT_DOUBLE_EQ(kkt_residuals(p, r).dual, 0.5);
  r.x[0] = 0.75;
  EXPECT_DOUBLE_EQ(kkt_residuals(p, r).primal, 0.25);
  EXPECT_DOUBLE_EQ(max_constraint_violation(p, r.x), 0.25);
}

TEST(CheckQpProblem, RejectsInconsistentSizesAndNonFiniteData) {
  Eigen::MatrixXd E = Eigen::MatrixXd::Identity(2, 2);
  Eigen::VectorXd F = Eigen::VectorXd::Zero(2), gamma = Eigen::VectorXd::Zero(1);
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(1, 2);
  EXPECT_NO_THROW(check_qp_problem({E, F, M, gamma}));
  Eigen::VectorXd F3 = Eigen::VectorXd::Zero(3);
  EXPECT_THROW(check_qp_problem({E, F3, M, gamma}), std::invalid_argument);
  Eigen::VectorXd gamma2 = Eigen::VectorXd::Zero(2);
  EXPECT_THROW(check_qp_problem({E, F, M, gamma2}), std::invalid_argument);
  F[1] = std::nan("");
  EXPECT_THROW(check_qp_problem({E, F, M, gamma}), std::invalid_argument);
  // Both backends refuse such a problem instead of returning NaN.
  QpResult r;
  EXPECT_THROW(make_qp_solver(QpBackend::kActiveSet)->solve({E, F, M, gamma}, &r),
               std::invalid_argument);
  EXPECT_THROW(make_qp_solver(QpBackend::kHildreth)->solve({E, F, M, gamma}, &r),
               std::invalid_argument);
}

TEST(QpSolvers, RejectAnIndefiniteHessian) {
  Eigen::MatrixXd E(2, 2);
  E << 1, 2, 2, 1;
  Eigen::VectorXd F = Eigen::VectorXd::Zero(2), gamma = Eigen::VectorXd::Zero(0);
  Eigen::MatrixXd M(0, 2);
  QpResult r;
  for (QpBackend b : {QpBackend::kActiveSet, QpBackend::kHildreth}) {
    EXPECT_THROW(make_qp_solver(b)->solve({E, F, M, gamma}, &r), std::invalid_argument);
  }
}

TEST(QpSolvers, NoConstraintsGiveTheUnconstrainedMinimum) {
  std::mt19937 rng(11);
  const testing::OwnedQp q = testing::random_feasible_qp(rng, 5, 0);
  const Eigen::VectorXd expected = -q.E.llt().solve(q.F);
  for (QpBackend b : {QpBackend::kActiveSet, QpBackend::kHildreth}) {
    QpResult r;
    make_qp_solver(b)->solve(q.view(), &r);
    EXPECT_EQ(r.status, QpStatus::kOptimal) << qp_backend_name(b);
    EXPECT_LE((r.x - expected).cwiseAbs().maxCoeff(), 1e-10 * (1 + expected.norm()));
    EXPECT_EQ(r.multipliers.size(), 0);
  }
}

}  // namespace
}  // namespace auvdive
