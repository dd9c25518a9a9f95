#include "controllers/mpc/pc_nmol.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <stdexcept>
#include <tuple>

#include "controllers/mpc/active_set.h"
#include "controllers/mpc/hildreth.h"
#include "tests/mpc/allocation_counter.h"
#include "tests/mpc/qp_fixtures.h"

namespace auvdive {
namespace {

using testing::ClosedLoopSample;
using testing::paper_pc_nmol;
using testing::run_paper_loop;

constexpr double kDeg = M_PI / 180.0;

auto ignore_step = [](const PcNmolController&, const Vector2&, const ControlOutput&) {};

// --- the paper's closed loop ------------------------------------------------

class PaperClosedLoop : public ::testing::TestWithParam<std::tuple<QpBackend, Linearization>> {};

// From rest to 3.5 m on the paper plant: every constraint of the paper's
// Sec. 3 holds on the true plant, and the depth settles within 5 cm by 40 s.
TEST_P(PaperClosedLoop, HoldsEveryConstraintAndSettlesBy40Seconds) {
  const auto [backend, lin] = GetParam();
  PcNmolController controller(paper_pc_nmol(backend, lin));
  int qps = 0, approximate = 0;
  Vector2 previous_fins = Vector2::Zero();
  const double du = 5 * kDeg * 0.1;
  const auto samples = run_paper_loop(
      controller, 60.0,
      [&](const PcNmolController& c, const Vector2& u_prev, const ControlOutput& out) {
        // Every command is inside the limits and one move from u(k-1).
        EXPECT_LE(std::abs(out.u[kBow]), 30 * kDeg + 1e-12);
        EXPECT_LE(std::abs(out.u[kStern]), 25 * kDeg + 1e-12);
        EXPECT_LE((out.u - u_prev).cwiseAbs().maxCoeff(), du + 1e-12);
        // Hildreth at its cap falls back to the exact plan (pc_nmol.h).
        if (backend == QpBackend::kActiveSet) {
          EXPECT_NE(out.status, SolveStatus::kFallback);
        }
        EXPECT_NE(out.status, SolveStatus::kInfeasible);
        EXPECT_NE(out.status, SolveStatus::kSoft);  // never needed here
        if (c.last_step_solved_qp()) {
          ++qps;
          EXPECT_GT(out.iterations, 0);
        } else {
          EXPECT_EQ(out.status, SolveStatus::kUnconstrained);
          EXPECT_EQ(out.iterations, 0);
        }
        if (out.status == SolveStatus::kApproximate || out.status == SolveStatus::kFallback) {
          ++approximate;
        }
      });
  ASSERT_EQ(samples.size(), 601u);
  double settled_error = 0.0, max_pitch = 0.0, max_depth = 0.0;
  for (const ClosedLoopSample& s : samples) {
    // The plant's elevators (servo output) and the true state.
    EXPECT_LE(std::abs(s.fins[kBow]), 30 * kDeg + 1e-12);
    EXPECT_LE(std::abs(s.fins[kStern]), 25 * kDeg + 1e-12);
    EXPECT_LE((s.fins - previous_fins).cwiseAbs().maxCoeff(), du + 1e-12);
    previous_fins = s.fins;
    max_pitch = std::max(max_pitch, std::abs(s.x[kPitch]));
    max_depth = std::max(max_depth, s.x[kDepth]);
    EXPECT_GE(s.x[kDepth], 0.0) << "t = " << s.t;  // never above the surface
    if (s.t >= 0.5) {
      EXPECT_GT(s.x[kDepth], 0.0) << "t = " << s.t;
    }
    if (s.t >= 40.0) settled_error = std::max(settled_error, std::abs(s.x[kDepth] - 3.5));
  }
  EXPECT_LE(max_pitch, 5 * kDeg);
  EXPECT_LT(max_depth, 5.0);
  EXPECT_LE(settled_error, 0.05);
  EXPECT_GT(qps, 100);  // the constraints were active for a good part of the dive
  if (backend == QpBackend::kActiveSet) {
    EXPECT_EQ(approximate, 0);
  }
  RecordProperty("qps", qps);
  RecordProperty("approximate", approximate);
}

INSTANTIATE_TEST_SUITE_P(
    BackendsAndLinearizations, PaperClosedLoop,
    ::testing::Combine(::testing::Values(QpBackend::kActiveSet, QpBackend::kHildreth),
                       ::testing::Values(Linearization::kPaper, Linearization::kTaylor,
                                         Linearization::kQuasiLpv)),
    [](const auto& info) {
      std::string name = std::string(qp_backend_name(std::get<0>(info.param))) + "_" +
                         linearization_name(std::get<1>(info.param));
      for (char& c : name) {
        if (c == '-') c = '_';
      }
      return name;
    });

// On the closed loop the hard problem is always feasible, so the exact
// penalty must give the hard solution, with every output multiplier of the
// hard problem well below soft_penalty.
TEST(PcNmol, SoftSolutionEqualsTheHardOneWhenTheHardProblemIsFeasible) {
  for (Linearization lin :
       {Linearization::kPaper, Linearization::kTaylor, Linearization::kQuasiLpv}) {
    PcNmolController controller(paper_pc_nmol(QpBackend::kActiveSet, lin));
    ActiveSetSolver exact;
    double largest_multiplier = 0.0;
    int compared = 0;
    run_paper_loop(controller, 60.0,
                   [&](const PcNmolController& c, const Vector2&, const ControlOutput& out) {
                     if (!c.last_step_solved_qp()) return;
                     QpResult hard;
                     exact.solve(c.last_hard_qp(), &hard);
                     ASSERT_EQ(hard.status, QpStatus::kOptimal);
                     EXPECT_LE((hard.x - c.plan()).cwiseAbs().maxCoeff(), 1e-9);
                     EXPECT_EQ(out.status, SolveStatus::kOptimal);
                     for (int i = c.first_output_row(); i < c.num_rows(); ++i) {
                       largest_multiplier = std::max(largest_multiplier, hard.multipliers[i]);
                     }
                     ++compared;
                   });
    EXPECT_GT(compared, 100);
    // About 1.5e2 on this run: a margin of more than 50 below the default.
    EXPECT_LT(largest_multiplier, PcNmolConfig{}.soft_penalty / 50) << linearization_name(lin);
    RecordProperty(std::string("largest_output_multiplier_") + linearization_name(lin),
                   std::to_string(largest_multiplier));
  }
}

// Both backends satisfy the KKT conditions of the soft QPs they are given
// in their own closed loop.
TEST(PcNmol, KktOfBothBackendsOnTheirOwnClosedLoopQps) {
  for (QpBackend backend : {QpBackend::kActiveSet, QpBackend::kHildreth}) {
    PcNmolController controller(paper_pc_nmol(backend));
    int checked = 0;
    run_paper_loop(
        controller, 60.0, [&](const PcNmolController& c, const Vector2&, const ControlOutput& out) {
          if (!c.last_step_solved_qp() || out.status == SolveStatus::kApproximate) {
            return;
          }
          QpResult r;
          // Solve the captured QP again, cold, with the same backend.
          make_qp_solver(backend)->solve(c.last_qp(), &r);
          if (r.status != QpStatus::kOptimal) return;  // Hildreth from zero: may cap
          testing::expect_kkt(c.last_qp(), r, backend == QpBackend::kActiveSet ? 1e-9 : 1e-6);
          ++checked;
        });
    EXPECT_GT(checked, 100) << qp_backend_name(backend);
  }
}

// --- the cost and constraints of one step -----------------------------------

Vector4 diving_state() {
  return Vector4(0.12, -0.01, 1.2, -0.03);
}

// E and F are Eq. 21: 1/2 dU'E dU + F'dU + const equals the tracking cost of
// the predicted outputs for any dU.
TEST(PcNmol, CostMatchesTheTrackingCostOfThePrediction) {
  PcNmolConfig cfg = paper_pc_nmol(QpBackend::kActiveSet);
  cfg.horizon.output_weight = 1.7;
  cfg.horizon.input_weight = 3.0;
  PcNmolController controller(cfg);
  const Vector2 u_prev(-0.2, -0.1);
  controller.step({5.0, diving_state(), u_prev, &testing::depth_step_reference()});
  const QpProblem qp = controller.last_hard_qp();
  const CondensedPrediction& pred = controller.prediction();
  const HorizonSpec& spec = cfg.horizon;
  const Eigen::VectorXd& y_ref = controller.stacked_reference();
  const Eigen::VectorXd& free = controller.free_response();
  const double constant = spec.output_weight * (free - y_ref).squaredNorm();
  std::mt19937 rng(8);
  std::normal_distribution<double> normal(0.0, 0.01);
  for (int trial = 0; trial < 10; ++trial) {
    Eigen::VectorXd dU(4);
    for (int i = 0; i < 4; ++i) dU[i] = normal(rng);
    const Eigen::VectorXd Y = free + pred.Theta * dU;
    const double quadratic = 0.5 * dU.dot(qp.E * dU) + qp.F.dot(dU) + constant;
    const double direct = tracking_cost(spec, Y, y_ref, dU);
    EXPECT_NEAR(quadratic, direct, 1e-10 * (1 + direct));
  }
  // The reference is previewed at t + i Ts.
  EXPECT_DOUBLE_EQ(y_ref[0], 3.5);
  EXPECT_DOUBLE_EQ(y_ref[1], 0.0);
}

// The rows are the bounds of Eq. 17-19 on the predicted plan.
TEST(PcNmol, RowsAreTheDeflectionRateAndOutputBoundsOfThePlan) {
  PcNmolController controller(paper_pc_nmol(QpBackend::kActiveSet));
  const Vector2 u_prev(-0.2, -0.1);
  controller.step({5.0, diving_state(), u_prev, &testing::depth_step_reference()});
  const QpProblem qp = controller.last_qp();
  const CondensedPrediction& pred = controller.prediction();
  // 16 deflection and rate rows; 4 output rows per step but the first step's
  // (zero rows, bounds hold here): 16 + 4 * 29.
  ASSERT_EQ(qp.M.rows(), 16 + 4 * 29);
  EXPECT_EQ(qp.soft_begin, 16);
  EXPECT_EQ(qp.soft_end, qp.M.rows());
  std::mt19937 rng(9);
  std::normal_distribution<double> normal(0.0, 0.02);
  int inside = 0, outside = 0;
  for (int trial = 0; trial < 400; ++trial) {
    Eigen::VectorXd dU(4);
    for (int i = 0; i < 4; ++i) dU[i] = (trial % 2 ? 0.2 : 1.0) * normal(rng);
    const Eigen::VectorXd Y = controller.free_response() + pred.Theta * dU;
    bool direct = true;
    Vector2 u = u_prev;
    for (int i = 0; i < 2; ++i) {
      u += dU.segment<2>(2 * i);
      direct &= std::abs(u[0]) <= 30 * kDeg && std::abs(u[1]) <= 25 * kDeg;
      direct &= dU.segment<2>(2 * i).cwiseAbs().maxCoeff() <= 0.5 * kDeg;
    }
    for (int i = 0; i < 30; ++i) {
      direct &= Y[2 * i] >= 0.0 && Y[2 * i] <= 5.0 && std::abs(Y[2 * i + 1]) <= 5 * kDeg;
    }
    const bool rows = ((qp.M * dU - qp.gamma).array() <= 0.0).all();
    EXPECT_EQ(rows, direct) << "trial " << trial;
    (rows ? inside : outside)++;
  }
  EXPECT_GT(inside, 20);
  EXPECT_GT(outside, 20);
}

// Far from every bound the unconstrained optimum -E^-1 F is the answer.
TEST(PcNmol, UnconstrainedOptimumNeedsNoQp) {
  PcNmolController controller(paper_pc_nmol(QpBackend::kHildreth));
  const ControlOutput out = controller.step(
      {0.0, Vector4(0.0, 0.0, 3.49, 0.0), Vector2::Zero(), &testing::depth_step_reference()});
  EXPECT_EQ(out.status, SolveStatus::kUnconstrained);
  EXPECT_EQ(out.iterations, 0);
  EXPECT_FALSE(controller.last_step_solved_qp());
  const QpProblem qp = controller.last_hard_qp();
  const Eigen::VectorXd expected = -qp.E.llt().solve(qp.F);
  EXPECT_LE((controller.plan() - expected).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_NEAR(out.u[0], expected[0], 1e-15);
  EXPECT_NEAR(out.u[1], expected[1], 1e-15);
}

// --- linearization ----------------------------------------------------------

Eigen::Matrix<double, 2, 4> first_psi_block(const PcNmolController& c) {
  return c.prediction().Psi.topRows<2>();
}

TEST(PcNmol, PaperLinearizationUsesThePreviousSamplesEstimate) {
  const DiveModel model = paper_model();
  const Vector4 x1(0.30, -0.02, 1.0, -0.04), x2(0.10, 0.03, 1.1, -0.02);
  PcNmolController paper(paper_pc_nmol(QpBackend::kActiveSet, Linearization::kPaper));
  const ReferenceFn& ref = testing::depth_step_reference();
  paper.step({0.0, x1, Vector2::Zero(), &ref});
  // The first step has no previous estimate: it linearizes about x1.
  EXPECT_LE((first_psi_block(paper) - model.C * (model.A + model.g_jacobian(x1))).norm(), 1e-15);
  paper.step({0.1, x2, Vector2::Zero(), &ref});
  EXPECT_LE((first_psi_block(paper) - model.C * (model.A + model.g_jacobian(x1))).norm(), 1e-15);
  EXPECT_EQ(paper.prediction().offset.cwiseAbs().maxCoeff(), 0.0);
  // After a reset there is no previous estimate again.
  paper.reset();
  paper.step({0.2, x2, Vector2::Zero(), &ref});
  EXPECT_LE((first_psi_block(paper) - model.C * (model.A + model.g_jacobian(x2))).norm(), 1e-15);
}

TEST(PcNmol, TaylorAndQuasiLpvLinearizeAboutTheCurrentEstimate) {
  const DiveModel model = paper_model();
  const Vector4 x1(0.30, -0.02, 1.0, -0.04), x2(0.10, 0.03, 1.1, -0.02);
  const ReferenceFn& ref = testing::depth_step_reference();
  PcNmolController taylor(paper_pc_nmol(QpBackend::kActiveSet, Linearization::kTaylor));
  taylor.step({0.0, x1, Vector2::Zero(), &ref});
  taylor.step({0.1, x2, Vector2::Zero(), &ref});
  const Matrix4 J = model.g_jacobian(x2);
  EXPECT_LE((first_psi_block(taylor) - model.C * (model.A + J)).norm(), 1e-15);
  // The Taylor model is exact at its point: its first free prediction is the
  // nonlinear model's step, whose C-part is rows 3, 4 (offset enters later).
  Eigen::VectorXd expected_offset2 = model.C * (model.g(x2) - J * x2);  // P_2 c = C c + C Ab c
  expected_offset2 += model.C * (model.A + J) * (model.g(x2) - J * x2);
  EXPECT_NEAR(taylor.prediction().offset[2], expected_offset2[0], 1e-15);
  EXPECT_NEAR(taylor.prediction().offset[3], expected_offset2[1], 1e-15);
  EXPECT_GT(taylor.prediction().offset.cwiseAbs().maxCoeff(), 0.0);
  PcNmolController lpv(paper_pc_nmol(QpBackend::kActiveSet, Linearization::kQuasiLpv));
  lpv.step({0.0, x1, Vector2::Zero(), &ref});
  lpv.step({0.1, x2, Vector2::Zero(), &ref});
  EXPECT_LE((first_psi_block(lpv) - model.C * (model.A + model.g_factor(x2))).norm(), 1e-15);
}

// --- soft output bounds -----------------------------------------------------

// A pitch already beyond its limit: the first step's pitch row is a zero
// row whose bound fails. The hard QP is infeasible, the soft step `soft`.
TEST(PcNmol, PitchBeyondItsLimitMakesTheHardProblemInfeasibleAndTheStepSoft) {
  for (QpBackend backend : {QpBackend::kActiveSet, QpBackend::kHildreth}) {
    PcNmolController controller(paper_pc_nmol(backend));
    const Vector4 x(0.0, 0.0, 2.0, 6 * kDeg);
    const Vector2 u_prev(0.1, -0.1);
    const ControlOutput out = controller.step({0.0, x, u_prev, &testing::depth_step_reference()});
    // The first step's pitch row is kept as a zero row with gamma = 5 - 6 deg.
    const QpProblem hard = controller.last_hard_qp();
    ASSERT_EQ(hard.M.rows(), 16 + 1 + 4 * 29);
    const int zero_row = controller.first_output_row();
    EXPECT_EQ(hard.M.row(zero_row).cwiseAbs().maxCoeff(), 0.0);
    EXPECT_NEAR(hard.gamma[zero_row], -1 * kDeg, 1e-15);
    QpResult r;
    ActiveSetSolver().solve(hard, &r);
    EXPECT_EQ(r.status, QpStatus::kInfeasible);
    HildrethSolver().solve(hard, &r);
    EXPECT_EQ(r.status, QpStatus::kInfeasible);
    // The step itself: output bounds relaxed, at least by the 1 deg nothing can change.
    // (Hildreth at its cap: the exact plan, status fallback.)
    EXPECT_TRUE(out.status == SolveStatus::kSoft || out.status == SolveStatus::kFallback)
        << solve_status_name(out.status);
    if (backend == QpBackend::kActiveSet) {
      EXPECT_EQ(out.status, SolveStatus::kSoft);
    }
    EXPECT_GE(out.max_violation, 1 * kDeg - 1e-12);
    EXPECT_LE((out.u - u_prev).cwiseAbs().maxCoeff(), 0.5 * kDeg + 1e-15);
  }
}

// A wave-like pitch moment (period 7.5 s) large enough that, from time to
// time, no admissible plan keeps the pitch within 5 degrees: the hard QP is
// infeasible there, and the controller still returns bounded, rate-limited
// moves, with status `soft` (active-set) and the violation it accepted.
TEST(PcNmol, WavePushMakesTheHardQpInfeasibleAndTheControllerStillActs) {
  const WaveLoadFn waves = [](double t, const Vector4&) {
    const double w = 2 * M_PI / 7.5;
    return t < 30.0 ? Vector2(0.0, 0.0)
                    : Vector2(600.0 * std::sin(w * t), 300.0 * std::sin(w * t + 1));
  };
  for (QpBackend backend : {QpBackend::kActiveSet, QpBackend::kHildreth}) {
    PcNmolController controller(paper_pc_nmol(backend));
    ActiveSetSolver exact;
    int hard_infeasible = 0, soft = 0, soft_when_infeasible = 0;
    double largest_violation = 0.0;
    const double du = 0.5 * kDeg;
    run_paper_loop(
        controller, 90.0,
        [&](const PcNmolController& c, const Vector2& u_prev, const ControlOutput& out) {
          ASSERT_TRUE(out.u.allFinite());
          EXPECT_LE(std::abs(out.u[kBow]), 30 * kDeg + 1e-12);
          EXPECT_LE(std::abs(out.u[kStern]), 25 * kDeg + 1e-12);
          EXPECT_LE((out.u - u_prev).cwiseAbs().maxCoeff(), du + 1e-12);
          EXPECT_TRUE(std::isfinite(out.max_violation));
          if (backend == QpBackend::kActiveSet) {
            EXPECT_NE(out.status, SolveStatus::kFallback);
          }
          EXPECT_NE(out.status, SolveStatus::kInfeasible);
          if (out.status == SolveStatus::kSoft) {
            ++soft;
            EXPECT_GT(out.max_violation, 0.0);
          }
          if (!c.last_step_solved_qp()) return;
          QpResult hard;
          exact.solve(c.last_hard_qp(), &hard);
          if (hard.status == QpStatus::kInfeasible) {
            ++hard_infeasible;
            if (out.status == SolveStatus::kSoft) ++soft_when_infeasible;
            largest_violation = std::max(largest_violation, out.max_violation);
          }
        },
        waves);
    EXPECT_GT(hard_infeasible, 10) << qp_backend_name(backend);
    if (backend == QpBackend::kActiveSet) {
      EXPECT_EQ(soft_when_infeasible, hard_infeasible);
      EXPECT_LT(largest_violation, 0.5);  // rad or m: relaxed, not abandoned
    }
    RecordProperty(std::string("hard_infeasible_") + qp_backend_name(backend), hard_infeasible);
    RecordProperty(std::string("soft_") + qp_backend_name(backend), soft);
  }
}

// --- bad input --------------------------------------------------------------

TEST(PcNmol, DeflectionBeyondItsLimitIsInfeasibleAndMovesBackByOneStep) {
  PcNmolController controller(paper_pc_nmol(QpBackend::kActiveSet));
  const Vector2 u_prev(40 * kDeg, 0.0);
  const ControlOutput out =
      controller.step({0.0, Vector4(0, 0, 1, 0), u_prev, &testing::depth_step_reference()});
  EXPECT_EQ(out.status, SolveStatus::kInfeasible);
  EXPECT_NEAR(out.u[kBow], 39.5 * kDeg, 1e-15);
  EXPECT_LE(std::abs(out.u[kStern]), 0.5 * kDeg + 1e-15);
  EXPECT_NEAR(out.max_violation, 9.5 * kDeg, 1e-12);
}

TEST(PcNmol, NonFiniteInputFallsBackAndMissingReferenceThrows) {
  PcNmolController controller(paper_pc_nmol(QpBackend::kActiveSet));
  const ReferenceFn& ref = testing::depth_step_reference();
  const Vector2 u_prev(-0.1, 0.05);
  const ControlOutput first = controller.step({0.0, diving_state(), u_prev, &ref});
  const Eigen::VectorXd plan = controller.plan();
  // NaN estimate: the previous plan's next move, rate-limited.
  Vector4 bad = diving_state();
  bad[kDepth] = std::nan("");
  const ControlOutput out = controller.step({0.1, bad, first.u, &ref});
  EXPECT_EQ(out.status, SolveStatus::kFallback);
  EXPECT_NEAR(out.u[0], first.u[0] + plan[2], 1e-15);
  EXPECT_NEAR(out.u[1], first.u[1] + plan[3], 1e-15);
  // NaN input: zero command, never NaN.
  const ControlOutput nan_input =
      controller.step({0.2, diving_state(), Vector2(std::nan(""), 0.0), &ref});
  EXPECT_EQ(nan_input.status, SolveStatus::kFallback);
  EXPECT_TRUE(nan_input.u.allFinite());
  // A reference that returns NaN.
  const ReferenceFn nan_ref = [](double) { return Vector2(std::nan(""), 0.0); };
  EXPECT_EQ(controller.step({0.3, diving_state(), u_prev, &nan_ref}).status,
            SolveStatus::kFallback);
  EXPECT_THROW(controller.step({0.4, diving_state(), u_prev, nullptr}), std::invalid_argument);
}

TEST(PcNmol, BadConfigurationsAreRejectedByName) {
  auto expect_error = [](PcNmolConfig c, const char* word) {
    try {
      PcNmolController controller(c);
      ADD_FAILURE() << "accepted a bad " << word;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(word), std::string::npos) << e.what();
    }
  };
  const PcNmolConfig good = paper_pc_nmol(QpBackend::kActiveSet);
  EXPECT_NO_THROW(PcNmolController{good});
  PcNmolConfig c = good;
  c.horizon.horizon = 0;
  expect_error(c, "horizon");
  c = good;
  c.horizon.control_horizon = 0;
  expect_error(c, "control_horizon");
  c = good;
  c.horizon.input_weight = 0.0;
  expect_error(c, "input_weight");
  c = good;
  c.horizon.period = 0.05;
  expect_error(c, "Ts");
  c = good;
  c.soft_penalty = 0.0;
  expect_error(c, "soft_penalty");
  c = good;
  c.hildreth_max_iterations = 0;
  expect_error(c, "hildreth_max_iterations");
  c = good;
  c.hildreth_tolerance = std::nan("");
  expect_error(c, "hildreth_tolerance");
  c = good;
  c.model.A(0, 0) = std::nan("");
  expect_error(c, "model");
  c = good;
  c.horizon.outputs.depth_max = -1.0;
  expect_error(c, "depth_min");
}

// --- no heap work per step --------------------------------------------------

TEST(PcNmol, StepsAllocateNothingOnceRunning) {
#ifdef AUVDIVE_COUNT_ALLOCATIONS
  for (QpBackend backend : {QpBackend::kActiveSet, QpBackend::kHildreth}) {
    PcNmolController controller(paper_pc_nmol(backend));
    const ReferenceFn& ref = testing::depth_step_reference();
    // A first pass over the loop sizes every buffer; the second must not allocate.
    const auto samples = run_paper_loop(controller, 60.0, ignore_step);
    Vector2 u_prev = Vector2::Zero();
    controller.reset();
    long allocated = 0;
    for (const ClosedLoopSample& s : samples) {
      const long before = testing::heap_allocations();
      const ControlOutput out = controller.step({s.t, s.x, u_prev, &ref});
      allocated += testing::heap_allocations() - before;
      u_prev = slew_and_saturate(u_prev, out.u, controller.config().horizon.actuator, 0.1);
    }
    EXPECT_EQ(allocated, 0) << qp_backend_name(backend);
  }
  // The counter does see heap work.
  const long before = testing::heap_allocations();
  Eigen::VectorXd probe = Eigen::VectorXd::LinSpaced(1000, 0.0, 1.0);
  EXPECT_NEAR(probe.sum(), 500.0, 1e-9);
  EXPECT_GT(testing::heap_allocations(), before);
#else
  GTEST_SKIP() << "allocation counting needs glibc without sanitizers";
#endif
}

}  // namespace
}  // namespace auvdive
