// Hildreth in the controller: a plan that breaks a deflection or rate row
// is never applied (the exact backend's plan is, with status fallback),
// and over-relaxation with the shifted warm start brings far fewer QPs to
// the sweep cap on the paper's closed loop.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "controllers/mpc/active_set.h"
#include "controllers/mpc/hildreth.h"
#include "tests/mpc/qp_fixtures.h"

namespace auvdive {
namespace {

// The scenario's default controller.hildreth_relaxation (src/sim/scenario.h).
constexpr double kScenarioRelaxation = 1.7;

using testing::soft_closed_loop_qps;

// Largest violation of the hard rows [0, hard_end) by x, each relative to
// 1 + |gamma_i| (the controller's and the active-set backend's tolerance).
double hard_row_violation(const QpProblem& p, int hard_end, const Eigen::VectorXd& x) {
  double worst = 0.0;
  for (int i = 0; i < hard_end; ++i) {
    worst =
        std::max(worst, (row_dot(p.M, i, x.data()) - p.gamma[i]) / (1.0 + std::abs(p.gamma[i])));
  }
  return worst;
}

TEST(HildrethSafety, AtASmallCapHildrethBreaksHardRows) {
  // The premise: one sweep from zero leaves plans outside the input bounds.
  HildrethSettings one;
  one.max_iterations = 1;
  one.polish = false;  // the sweeps alone
  HildrethSolver hildreth(one);
  int broken = 0;
  for (const auto& q : soft_closed_loop_qps()) {
    QpResult r;
    hildreth.solve(q.view(), &r);
    if (hard_row_violation(q.view(), q.soft_begin, r.x) > 1e-6) ++broken;
  }
  EXPECT_GT(broken, 0);
}

TEST(HildrethSafety, APlanThatBreaksAHardRowIsReplacedByTheExactOne) {
  PcNmolConfig c = testing::paper_pc_nmol(QpBackend::kHildreth);
  c.hildreth_max_iterations = 1;  // a cap small enough to break hard rows
  c.hildreth_relaxation = 1.0;
  c.hildreth_polish = false;  // the sweeps alone
  PcNmolController controller(c);
  ActiveSetSolver exact;
  int qps = 0, fallbacks = 0;
  double worst = 0.0;
  testing::run_paper_loop(
      controller, 60.0, [&](const PcNmolController& cc, const Vector2&, const ControlOutput& o) {
        if (!cc.last_step_solved_qp()) return;
        ++qps;
        const QpProblem p = cc.last_qp();
        // Every plan the controller applies meets every deflection and rate row.
        worst = std::max(worst, hard_row_violation(p, cc.first_output_row(), cc.plan()));
        if (o.status != SolveStatus::kFallback) return;
        ++fallbacks;
        // ... and a fallback plan is the exact backend's plan of the same QP.
        QpResult r;
        exact.solve(p, &r);
        EXPECT_LE((cc.plan() - r.x).cwiseAbs().maxCoeff(), 1e-12);
        EXPECT_LE(o.max_violation, std::max(r.max_violation, r.soft_violation) + 1e-12);
      });
  ASSERT_GT(qps, 100);
  EXPECT_LE(worst, 1e-9);
  EXPECT_GT(fallbacks, 0);
}

TEST(HildrethConvergence, OverRelaxationNeedsFarFewerSweepsOnTheIllConditionedQps) {
  // From zero, with a cap high enough for both: the plain step (omega = 1,
  // the paper's) against the scenario default's over-relaxed one.
  HildrethSettings plain, relaxed;
  plain.max_iterations = relaxed.max_iterations = 20000;
  plain.polish = relaxed.polish = false;  // the sweeps alone
  relaxed.relaxation = kScenarioRelaxation;
  HildrethSolver a(plain), b(relaxed);
  long sweeps_plain = 0, sweeps_relaxed = 0;
  int worst_plain = 0, worst_relaxed = 0, capped_relaxed = 0;
  for (const auto& q : soft_closed_loop_qps()) {
    QpResult ra, rb;
    a.solve(q.view(), &ra);
    b.solve(q.view(), &rb);
    sweeps_plain += ra.iterations;
    sweeps_relaxed += rb.iterations;
    worst_plain = std::max(worst_plain, ra.iterations);
    worst_relaxed = std::max(worst_relaxed, rb.iterations);
    capped_relaxed += rb.status != QpStatus::kOptimal;
  }
  // Measured from zero on these 273 QPs: omega = 1 takes 500 sweeps per QP
  // on average and leaves 2 at the cap; omega = 1.6 and 1.8 take 250 and
  // 216, none at the cap.
  EXPECT_EQ(capped_relaxed, 0);
  EXPECT_LT(sweeps_relaxed, 0.7 * sweeps_plain);
  EXPECT_LT(worst_relaxed, 0.5 * worst_plain);
}

TEST(HildrethConvergence, TheScenarioDefaultsBringFarFewerClosedLoopQpsToTheCap) {
  // The paper's closed loop at the default cap of 200 sweeps: the plain
  // step from zero (as the paper) against over-relaxation with the shifted
  // warm start (the scenario's defaults). A QP at the cap shows as
  // approximate (plan within the hard rows) or fallback (exact plan).
  auto at_cap = [](double relaxation, bool warm_start, bool polish) {
    PcNmolConfig c = testing::paper_pc_nmol(QpBackend::kHildreth);
    c.hildreth_relaxation = relaxation;
    c.hildreth_warm_start = warm_start;
    c.hildreth_polish = polish;
    PcNmolController controller(c);
    int n = 0;
    testing::run_paper_loop(
        controller, 60.0, [&](const PcNmolController&, const Vector2&, const ControlOutput& o) {
          n += o.status == SolveStatus::kApproximate || o.status == SolveStatus::kFallback;
        });
    return n;
  };
  const int plain = at_cap(1.0, false, false);
  const int defaults = at_cap(kScenarioRelaxation, true, true);
  EXPECT_GE(plain, 35);  // measured 43 (1 approximate, 42 fallback) of 273 QPs
  EXPECT_LE(defaults, plain / 2);
}

TEST(HildrethSafety, TheActiveSetControllerNeverFallsBack) {
  PcNmolController controller(testing::paper_pc_nmol(QpBackend::kActiveSet));
  int fallbacks = 0;
  testing::run_paper_loop(controller, 60.0,
                          [&](const PcNmolController&, const Vector2&, const ControlOutput& o) {
                            fallbacks += o.status == SolveStatus::kFallback;
                          });
  EXPECT_EQ(fallbacks, 0);
}

}  // namespace
}  // namespace auvdive
