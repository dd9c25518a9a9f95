// Hildreth's active-set polish (hildreth.h): the QPs on which the sweeps
// alone stall (soft rows saturated at their penalty behind a vertex of hard
// rows, or a warm start with soft multipliers at the penalty that must
// come back to zero) converge at the default cap and equal the analytic
// optimum and the active-set backend's; degenerate and duplicate rows
// through one vertex do not confuse it; on the paper's closed loop far
// fewer QPs reach the cap, and every converged one equals the active-set
// solution.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "controllers/mpc/active_set.h"
#include "controllers/mpc/hildreth.h"
#include "tests/mpc/qp_fixtures.h"

namespace auvdive {
namespace {

using testing::OwnedQp;

constexpr double kPenalty = 1e4;  // PC-NMOL's soft_penalty

HildrethSettings defaults(bool polish) {
  HildrethSettings s;  // 200 sweeps, tolerance 1e-8
  s.relaxation = 1.7;  // the scenario's default
  s.polish = polish;
  return s;
}

// The structure of PC-NMOL's stalled QPs in two variables: min 1/2 |x|^2
// with the hard rows x1 >= a, x2 >= b (a vertex at (a, b)) and `soft` rows
// c_k' x <= c_k' (a, b) + offset_k at penalty rho, c_k = (cos t_k, sin t_k)
// with t_k in (0, pi/2): every c_k lies in the span of the two hard normals.
// A negative offset makes row k violated at the vertex (and at the optimum,
// since the hard rows forbid moving against c_k).
OwnedQp vertex_with_soft_rows(double a, double b, int soft, double offset) {
  OwnedQp q;
  q.E = Eigen::MatrixXd::Identity(2, 2);
  q.F = Eigen::VectorXd::Zero(2);
  q.M.resize(2 + soft, 2);
  q.gamma.resize(2 + soft);
  q.M.row(0) << -1.0, 0.0;
  q.M.row(1) << 0.0, -1.0;
  q.gamma << -a, -b, Eigen::VectorXd::Zero(soft);
  for (int k = 0; k < soft; ++k) {
    const double t = (k + 1) * M_PI / (2.0 * (soft + 1));
    q.M.row(2 + k) << std::cos(t), std::sin(t);
    q.gamma[2 + k] = std::cos(t) * a + std::sin(t) * b + offset * (1.0 + 0.1 * k);
  }
  q.soft_begin = 2;
  q.soft_end = 2 + soft;
  q.soft_penalty = kPenalty;
  return q;
}

TEST(HildrethPolish, SoftRowsSaturatedBehindAVertexConvergeAtTheCapToTheAnalyticOptimum) {
  // Violated by 1 cm: x* = (a, b), every soft multiplier at rho, and by
  // stationarity the hard ones (a, b) + rho sum_k c_k.
  const double a = 0.3, b = 0.2;
  const int soft = 20;
  const OwnedQp q = vertex_with_soft_rows(a, b, soft, -0.01);
  Eigen::Vector2d hard_multipliers(a, b);
  for (int k = 0; k < soft; ++k) hard_multipliers += kPenalty * q.M.row(2 + k).transpose();

  // The premise: the sweeps alone climb the soft multipliers by about
  // violation / H_ii per sweep, far from rho = 1e4 at the cap.
  QpResult plain;
  HildrethSolver(defaults(false)).solve(q.view(), &plain);
  EXPECT_EQ(plain.status, QpStatus::kApproximate);
  EXPECT_LT(plain.multipliers.tail(soft).maxCoeff(), 0.1 * kPenalty);

  QpResult r, exact;
  HildrethSolver(defaults(true)).solve(q.view(), &r);
  ActiveSetSolver().solve(q.view(), &exact);
  ASSERT_EQ(r.status, QpStatus::kOptimal);
  EXPECT_LT(r.iterations, HildrethSettings{}.max_iterations);
  // (x~ = x~0 - sum lambda_i w_i with multipliers of 1e5: rounding of 1e-11)
  EXPECT_NEAR(r.x[0], a, 1e-10);
  EXPECT_NEAR(r.x[1], b, 1e-10);
  for (int k = 0; k < soft; ++k) EXPECT_EQ(r.multipliers[2 + k], kPenalty) << "soft row " << k;
  EXPECT_NEAR(r.multipliers[0], hard_multipliers[0], 1e-9 * hard_multipliers[0]);
  EXPECT_NEAR(r.multipliers[1], hard_multipliers[1], 1e-9 * hard_multipliers[1]);
  EXPECT_LE((r.x - exact.x).cwiseAbs().maxCoeff(), 1e-10);
  testing::expect_kkt(q.view(), r, 1e-9);
}

TEST(HildrethPolish, AWarmStartWithSoftMultipliersAtThePenaltyComesBackDown) {
  // The same vertex with the soft rows now satisfied (by 1 cm), started
  // from the previous sample's multipliers: every soft row at rho. The
  // optimum: x* = (a, b), soft multipliers 0, hard ones (a, b).
  const double a = 0.3, b = 0.2;
  const int soft = 20;
  const OwnedQp q = vertex_with_soft_rows(a, b, soft, 0.01);
  Eigen::VectorXd start = Eigen::VectorXd::Zero(2 + soft);
  start.tail(soft).setConstant(kPenalty);
  start.head(2) = Eigen::Vector2d(a, b);
  for (int k = 0; k < soft; ++k) start.head(2) += kPenalty * q.M.row(2 + k).transpose();
  QpProblem p = q.view();
  p.dual_start = &start;

  QpResult plain;
  HildrethSolver(defaults(false)).solve(p, &plain);
  EXPECT_EQ(plain.status, QpStatus::kApproximate);  // the premise

  QpResult r;
  HildrethSolver(defaults(true)).solve(p, &r);
  ASSERT_EQ(r.status, QpStatus::kOptimal);
  EXPECT_NEAR(r.x[0], a, 1e-12);
  EXPECT_NEAR(r.x[1], b, 1e-12);
  EXPECT_NEAR(r.multipliers[0], a, 1e-12);
  EXPECT_NEAR(r.multipliers[1], b, 1e-12);
  EXPECT_EQ(r.multipliers.tail(soft).maxCoeff(), 0.0);
}

TEST(HildrethPolish, DuplicateAndRedundantRowsThroughOneVertex) {
  // min 1/2 |x|^2 - 2 x1 - 2 x2 with x1 <= 1 twice (a deflection and a rate
  // row with the same normal and bound), x2 <= 1 and x1 + x2 <= 2, all
  // through the vertex (1, 1), plus two soft copies of x1 <= 1: x* = (1, 1)
  // with multipliers that are not unique. The polish picks independent
  // rows; the result must satisfy KKT.
  OwnedQp q;
  q.E = Eigen::MatrixXd::Identity(2, 2);
  q.F = Eigen::Vector2d(-2.0, -2.0);
  q.M.resize(6, 2);
  q.M << 1, 0, 1, 0, 0, 1, 1, 1, 1, 0, 1, 0;
  q.gamma = Eigen::VectorXd::Constant(6, 1.0);
  q.gamma[3] = 2.0;
  q.soft_begin = 4;
  q.soft_end = 6;
  q.soft_penalty = kPenalty;
  const Eigen::VectorXd high = Eigen::VectorXd::Constant(6, 5.0);  // a warm start above all
  for (const Eigen::VectorXd* start : {static_cast<const Eigen::VectorXd*>(nullptr), &high}) {
    QpProblem p = q.view();
    p.dual_start = start;
    QpResult r;
    HildrethSolver(defaults(true)).solve(p, &r);
    ASSERT_EQ(r.status, QpStatus::kOptimal);
    EXPECT_NEAR(r.x[0], 1.0, 1e-12);
    EXPECT_NEAR(r.x[1], 1.0, 1e-12);
    testing::expect_kkt(p, r, 1e-12);
  }
}

TEST(HildrethPolish, FewerCappedQpsOnThePaperLoopAndTheActiveSetSolution) {
  // From zero, at the default cap: the sweeps alone leave some QPs at the
  // cap; with the polish far fewer, and every converged QP has the
  // active-set solution.
  const auto& qps = testing::soft_closed_loop_qps();
  ASSERT_GT(qps.size(), 100u);
  HildrethSolver plain(defaults(false)), polished(defaults(true));
  ActiveSetSolver active_set;
  int capped_plain = 0, capped = 0;
  double worst = 0.0;
  for (const OwnedQp& q : qps) {
    QpResult exact, a, b;
    active_set.solve(q.view(), &exact);
    plain.solve(q.view(), &a);
    polished.solve(q.view(), &b);
    capped_plain += a.status != QpStatus::kOptimal;
    capped += b.status != QpStatus::kOptimal;
    if (b.status != QpStatus::kOptimal) continue;
    worst = std::max(worst, (b.x - exact.x).cwiseAbs().maxCoeff());
    testing::expect_kkt(q.view(), b, 1e-8);
  }
  EXPECT_GT(capped_plain, 0);
  EXPECT_LE(capped, capped_plain * 2 / 3);  // measured 20 against 35 of 273
  EXPECT_LE(worst, 1e-8);                   // radians of the moves
}

TEST(HildrethPolish, TheClosedLoopAppliesTheExactPlansAndRarelyFallsBack) {
  // The paper's loop with the scenario's Hildreth (omega 1.7, shifted warm
  // start, polish): every applied plan equals the active-set plan of the
  // same QP, and far fewer steps fall back than with the sweeps alone.
  auto run = [](bool polish, double* worst) {
    PcNmolConfig c = testing::paper_pc_nmol(QpBackend::kHildreth);
    c.hildreth_relaxation = 1.7;
    c.hildreth_polish = polish;
    PcNmolController controller(c);
    ActiveSetSolver exact;
    int fallbacks = 0;
    testing::run_paper_loop(
        controller, 60.0, [&](const PcNmolController& cc, const Vector2&, const ControlOutput& o) {
          if (!cc.last_step_solved_qp()) return;
          fallbacks += o.status == SolveStatus::kFallback;
          QpResult r;
          exact.solve(cc.last_qp(), &r);
          *worst = std::max(*worst, (cc.plan() - r.x).cwiseAbs().maxCoeff());
        });
    return fallbacks;
  };
  double worst_plain = 0.0, worst = 0.0;
  const int plain = run(false, &worst_plain);
  const int polished = run(true, &worst);
  EXPECT_GE(plain, 10);            // measured 19 of 273 QPs
  EXPECT_LE(polished, plain / 2);  // measured 8
  EXPECT_LE(worst, 1e-8);
}

}  // namespace
}  // namespace auvdive
