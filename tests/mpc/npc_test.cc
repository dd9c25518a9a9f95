// NPC against a second method and invariants: its gradients against finite
// differences, its moves against PC-NMOL's where both solve the same
// problem (g switched off: the linear prediction is then exact), its plans
// against the deflection and rate bounds, its closed loop on the paper
// plant, and its fallback path.
#include "controllers/mpc/npc.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "controllers/mpc/pc_nmol.h"
#include "src/plant/paper_model.h"
#include "src/plant/paper_plant.h"

namespace auvdive {
namespace {

constexpr double kDeg = M_PI / 180.0;

const ReferenceFn& depth_step() {
  static const ReferenceFn ref = [](double) { return Vector2(3.5, 0.0); };
  return ref;
}

// No time limit: a loaded machine must not change what a test sees (a
// step takes about 0.3 ms, but preemption has been seen to stretch one
// past the default 50 ms).
NpcConfig npc_config(const DiveModel& model) {
  NpcConfig c;
  c.model = model;
  c.max_time = 0.0;
  return c;
}

PcNmolConfig pc_nmol_config(const DiveModel& model) {
  PcNmolConfig c;
  c.model = model;
  return c;
}

// States of a dive, from rest to near the target, some with elevators near
// their limits or pitch near its bound (so that every kind of row is active
// somewhere).
struct Case {
  Vector4 x;
  Vector2 u_prev;
};
std::vector<Case> dive_states() {
  return {
      {Vector4(0.0, 0.0, 0.0, 0.0), Vector2(0.0, 0.0)},                   // rest: rate bound
      {Vector4(0.05, 0.01, 0.3, 0.04), Vector2(-0.1, 0.1)},               // diving
      {Vector4(0.1, 0.02, 1.5, 4.8 * kDeg), Vector2(-0.2, 0.2)},          // pitch near bound
      {Vector4(0.02, -0.01, 3.3, 0.02), Vector2(0.05, -0.05)},            // near target
      {Vector4(0.0, 0.0, 2.0, 0.0), Vector2(29.8 * kDeg, -24.9 * kDeg)},  // at deflection limits
      {Vector4(-0.05, 0.0, 4.9, -3.0 * kDeg), Vector2(0.0, 0.0)},         // near depth_max
  };
}

TEST(NpcTest, GradientsMatchFiniteDifferences) {
  // The full nonlinear model, an iterate away from zero: central
  // differences (h = 1e-6, truncation O(h^2) ~ 1e-12 of curvature) against
  // the forward sensitivities.
  NpcController npc(npc_config(paper_model()));
  for (const Case& c : dive_states()) {
    npc.step({0.0, c.x, c.u_prev, &depth_step()});
    Eigen::VectorXd dU(4);
    dU << 0.004, -0.006, -0.003, 0.007;
    Eigen::VectorXd grad;
    Eigen::MatrixXd jac;
    npc.cost(dU, &grad);
    const Eigen::VectorXd rows = npc.constraints(dU, &jac);
    const double h = 1e-6;
    for (int j = 0; j < 4; ++j) {
      Eigen::VectorXd plus = dU, minus = dU;
      plus[j] += h;
      minus[j] -= h;
      const double fd = (npc.cost(plus) - npc.cost(minus)) / (2 * h);
      EXPECT_NEAR(grad[j], fd, 1e-6 * (1.0 + std::abs(fd))) << "cost, move " << j;
      const Eigen::VectorXd fd_rows = (npc.constraints(plus) - npc.constraints(minus)) / (2 * h);
      for (Eigen::Index r = 0; r < rows.size(); ++r) {
        ASSERT_NEAR(jac(r, j), fd_rows[r], 1e-7 * (1.0 + std::abs(fd_rows[r])))
            << "row " << r << ", move " << j;
      }
    }
  }
}

TEST(NpcTest, PredictionIteratesTheFullModel) {
  // The prediction is the model's own step, input held after the last move.
  const DiveModel m = paper_model();
  NpcConfig c = npc_config(m);
  const HorizonSpec& spec = c.horizon;
  const Vector4 x0(0.1, 0.02, 1.0, 0.05);
  const Vector2 u_prev(0.1, -0.1);
  Eigen::VectorXd dU(4);
  dU << 0.005, -0.005, 0.002, 0.001;
  NonlinearPrediction p;
  predict_nonlinear(m, spec, x0, u_prev, dU, &p);
  Vector4 x = x0;
  Vector2 u = u_prev + dU.head<2>();
  for (int i = 0; i < spec.horizon; ++i) {
    if (i == 1) u += dU.tail<2>();
    x = m.step(x, u);
    EXPECT_NEAR(p.Y[2 * i], x[kDepth], 1e-12);
    EXPECT_NEAR(p.Y[2 * i + 1], x[kPitch], 1e-12);
  }
}

TEST(NpcTest, WithoutNonlinearityAgreesWithPcNmol) {
  // g = 0: PC-NMOL's condensed prediction is exact, so both controllers
  // minimize the same convex QP with the same (soft) rows. The first moves
  // must agree to 1e-7 rad (1e-5 of the 8.7e-3 rad move limit; they agree
  // to about 1e-11 at the default ftol_rel = 1e-6).
  const DiveModel linear = paper_model().without_nonlinearity();
  const NpcConfig nc = npc_config(linear);
  int constrained = 0, soft = 0;
  for (const Case& c : dive_states()) {
    NpcController npc(nc);
    PcNmolController pc(pc_nmol_config(linear));
    const ControlInput in{0.0, c.x, c.u_prev, &depth_step()};
    const ControlOutput a = npc.step(in);
    const ControlOutput b = pc.step(in);
    ASSERT_NE(a.status, SolveStatus::kFallback) << npc.last_failure();
    if (b.status != SolveStatus::kUnconstrained) ++constrained;
    if (b.status == SolveStatus::kSoft) ++soft;
    EXPECT_NEAR(a.u[kBow], b.u[kBow], 1e-7) << "state z = " << c.x[kDepth];
    EXPECT_NEAR(a.u[kStern], b.u[kStern], 1e-7) << "state z = " << c.x[kDepth];
    EXPECT_EQ(a.status == SolveStatus::kSoft, b.status == SolveStatus::kSoft);
  }
  EXPECT_GE(constrained, 4);  // rate-bound, deflection-bound and soft steps among them
  EXPECT_GE(soft, 3);
}

// Runs NPC on the paper plant from rest toward 3.5 m, calling `check` with
// each step.
template <typename Check>
void run_paper_loop(NpcController* npc, double duration, Check check) {
  PaperPlantConfig pc;
  pc.model = paper_model();
  PaperModelPlant plant(pc);
  plant.reset(Vector4::Zero());
  Vector2 u_prev = Vector2::Zero();
  const int steps = static_cast<int>(std::lround(duration / 0.1));
  for (int k = 0; k <= steps; ++k) {
    const double t = k * 0.1;
    const Vector4 x = plant.state();
    const ControlOutput out = npc->step({t, x, u_prev, &depth_step()});
    check(t, x, u_prev, out);
    ASSERT_TRUE(plant.advance(out.u, 0.1)) << plant.failure();
    u_prev = plant.fins();
  }
}

TEST(NpcTest, PlansSatisfyDeflectionAndRateBounds) {
  NpcController npc(npc_config(paper_model()));
  const ActuatorLimits lim;
  const double du = lim.rate_limit * 0.1, tol = 1e-6;
  int fallbacks = 0;
  run_paper_loop(&npc, 40.0,
                 [&](double, const Vector4&, const Vector2& u_prev, const ControlOutput& out) {
                   if (out.status == SolveStatus::kFallback) {
                     ++fallbacks;
                     return;
                   }
                   const Eigen::VectorXd& plan = npc.plan();
                   Vector2 u = u_prev;
                   for (int i = 0; i < 2; ++i) {
                     u += plan.segment<2>(2 * i);
                     EXPECT_LE(plan.segment<2>(2 * i).cwiseAbs().maxCoeff(), du + tol);
                     EXPECT_LE(std::abs(u[kBow]), lim.bow_limit + tol);
                     EXPECT_LE(std::abs(u[kStern]), lim.stern_limit + tol);
                   }
                   EXPECT_LE(out.max_violation, tol) << "status " << solve_status_name(out.status);
                 });
  EXPECT_EQ(fallbacks, 0);
}

TEST(NpcTest, ClosedLoopOnPaperPlantSettlesAtTarget) {
  NpcController npc(npc_config(paper_model()));
  double worst_after_40 = 0.0, max_pitch = 0.0;
  run_paper_loop(&npc, 60.0, [&](double t, const Vector4& x, const Vector2&, const ControlOutput&) {
    if (t >= 40.0) worst_after_40 = std::max(worst_after_40, std::abs(x[kDepth] - 3.5));
    max_pitch = std::max(max_pitch, std::abs(x[kPitch]));
  });
  EXPECT_LT(worst_after_40, 0.05);
  // The soft pitch bound holds on the plant to within a tenth of a degree.
  EXPECT_LT(max_pitch, 5.1 * kDeg);
}

TEST(NpcTest, ForcedFailureFallsBackAndHolds) {
  NpcConfig c = npc_config(paper_model());
  c.force_failure = true;
  NpcController npc(c);
  const Vector2 u_prev(0.1, -0.05);
  const ControlOutput out = npc.step({0.0, Vector4(0, 0, 1.0, 0), u_prev, &depth_step()});
  EXPECT_EQ(out.status, SolveStatus::kFallback);
  EXPECT_EQ(npc.last_failure(), "forced stop");
  // No previous plan: the input is held.
  EXPECT_EQ(out.u, u_prev);
  EXPECT_STREQ(solve_status_name(out.status), "fallback");
}

TEST(NpcTest, FallbackAppliesThePreviousPlansNextMove) {
  NpcController npc(npc_config(paper_model()));
  const Vector2 u0(0.0, 0.0);
  const ControlOutput first = npc.step({0.0, Vector4::Zero(), u0, &depth_step()});
  ASSERT_NE(first.status, SolveStatus::kFallback);
  const Eigen::VectorXd plan = npc.plan();
  // A non-finite estimate: the second move of the last plan is applied.
  const Vector4 bad(NAN, 0, 0, 0);
  const ControlOutput second = npc.step({0.1, bad, first.u, &depth_step()});
  EXPECT_EQ(second.status, SolveStatus::kFallback);
  EXPECT_NEAR(second.u[kBow], first.u[kBow] + plan[2], 1e-12);
  EXPECT_NEAR(second.u[kStern], first.u[kStern] + plan[3], 1e-12);
  // The plan is used up (Nu = 2): a further fallback holds the input.
  const ControlOutput third = npc.step({0.2, bad, second.u, &depth_step()});
  EXPECT_EQ(third.status, SolveStatus::kFallback);
  EXPECT_EQ(third.u, second.u);
  // And a good estimate solves again.
  const ControlOutput fourth = npc.step({0.3, Vector4::Zero(), third.u, &depth_step()});
  EXPECT_NE(fourth.status, SolveStatus::kFallback);
}

TEST(NpcTest, RejectsBadConfiguration) {
  NpcConfig c = npc_config(paper_model());
  c.max_iterations = 0;
  EXPECT_THROW(NpcController{c}, std::invalid_argument);
  c = npc_config(paper_model());
  c.horizon.period = 0.2;
  EXPECT_THROW(NpcController{c}, std::invalid_argument);
  c = npc_config(paper_model());
  c.soft_penalty = -1;
  EXPECT_THROW(NpcController{c}, std::invalid_argument);
  NpcController ok(npc_config(paper_model()));
  EXPECT_THROW(ok.step({0.0, Vector4::Zero(), Vector2::Zero(), nullptr}), std::invalid_argument);
}

}  // namespace
}  // namespace auvdive
