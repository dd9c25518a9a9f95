// QPs for the backend tests: random strictly convex QPs with a known
// feasible point, and the QPs the PC-NMOL controller builds on the paper's
// closed loop (rest to 3.5 m, soft output rows), plus a KKT check with
// tolerances scaled by the problem's size.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <vector>

#include "controllers/mpc/pc_nmol.h"
#include "controllers/mpc/qp.h"
#include "src/plant/paper_model.h"
#include "src/plant/paper_plant.h"
#include "tests/mpc/owned_qp.h"

namespace auvdive::testing {

// min 1/2 (x - 2)^2 with the one soft row x <= 1 at penalty rho: the row
// holds (x = 1, lambda = 1) while rho >= 1 and gives way (x = 2 - rho,
// lambda = rho) below.
inline OwnedQp one_soft_row_qp(double rho) {
  OwnedQp q{Eigen::MatrixXd::Ones(1, 1),
            Eigen::VectorXd::Constant(1, -2.0),
            Eigen::MatrixXd::Ones(1, 1),
            Eigen::VectorXd::Ones(1),
            0,
            1,
            rho};
  return q;
}

// E = A'A + 0.1 I, Gaussian F and M, gamma = M x0 + slack with slack >= 0
// and a share `tight` of the rows exactly active at x0 (degenerate vertices).
inline OwnedQp random_feasible_qp(std::mt19937& rng, int n, int m, double tight = 0.3) {
  std::normal_distribution<double> normal(0.0, 1.0);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  OwnedQp q;
  Eigen::MatrixXd A(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) A(i, j) = normal(rng);
  q.E = A.transpose() * A + 0.1 * Eigen::MatrixXd::Identity(n, n);
  q.F.resize(n);
  for (int i = 0; i < n; ++i) q.F[i] = 3.0 * normal(rng);
  q.M.resize(m, n);
  for (int i = 0; i < m; ++i)
    for (int j = 0; j < n; ++j) q.M(i, j) = normal(rng);
  Eigen::VectorXd x0(n);
  for (int i = 0; i < n; ++i) x0[i] = normal(rng);
  q.gamma = q.M * x0;
  for (int i = 0; i < m; ++i) {
    if (uniform(rng) >= tight) q.gamma[i] += uniform(rng);
  }
  return q;
}

// The same with rows [soft_begin, m) soft at penalty rho, their bounds
// pulled in by `pull` so that some of them bind or give way.
inline OwnedQp random_soft_qp(std::mt19937& rng, int n, int m, int soft_begin, double rho,
                              double pull) {
  OwnedQp q = random_feasible_qp(rng, n, m, 0.3);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  for (int i = soft_begin; i < m; ++i) q.gamma[i] -= pull * uniform(rng);
  q.soft_begin = soft_begin;
  q.soft_end = m;
  q.soft_penalty = rho;
  return q;
}

// Largest absolute entries, for scaling tolerances.
inline double scale_of(const QpProblem& p, const QpResult& r) {
  double s = 1.0;
  s = std::max(s, p.F.cwiseAbs().maxCoeff());
  s = std::max(s, p.E.cwiseAbs().maxCoeff() * r.x.cwiseAbs().maxCoeff());
  if (p.M.rows() > 0) {
    s = std::max(s, p.gamma.cwiseAbs().maxCoeff());
    s = std::max(s, p.M.cwiseAbs().maxCoeff() * r.multipliers.cwiseAbs().maxCoeff());
  }
  return s;
}

// The scale of the complementarity products: multipliers times slacks.
inline double product_scale_of(const QpProblem& p, const QpResult& r) {
  double lambda = 1.0, slack = 1.0;
  if (p.M.rows() > 0) {
    lambda = std::max(lambda, r.multipliers.cwiseAbs().maxCoeff());
    slack = std::max(slack, p.gamma.cwiseAbs().maxCoeff());
    slack = std::max(slack, (p.M * r.x).cwiseAbs().maxCoeff());
  }
  return lambda * slack;
}

// Stationarity, primal and dual feasibility and complementarity within
// tol relative to the problem's scale.
inline void expect_kkt(const QpProblem& p, const QpResult& r, double tol) {
  ASSERT_TRUE(r.x.allFinite());
  ASSERT_TRUE(r.multipliers.allFinite());
  const KktResiduals k = kkt_residuals(p, r);
  const double s = scale_of(p, r);
  EXPECT_LE(k.stationarity, tol * s);
  EXPECT_LE(k.primal, tol * s);
  EXPECT_LE(k.dual, 0.0);
  EXPECT_LE(k.complementarity, tol * product_scale_of(p, r));
}

// The closed loop of the paper set-up: paper plant from rest, reference
// [3.5 m, 0], 60 s, the default PC-NMOL configuration with `backend`.
struct ClosedLoopSample {
  double t;
  Vector4 x;      // true state at t (also the controller's estimate)
  Vector2 fins;   // elevators during [t - Ts, t)
  Vector2 u_cmd;  // command at t
  ControlOutput out;
};

inline PcNmolConfig paper_pc_nmol(QpBackend backend, Linearization lin = Linearization::kPaper) {
  PcNmolConfig c;
  c.model = paper_model();
  c.qp_solver = backend;
  c.linearization = lin;
  return c;
}

inline const ReferenceFn& depth_step_reference() {
  static const ReferenceFn ref = [](double) { return Vector2(3.5, 0.0); };
  return ref;
}

// Runs the loop; `on_step` (optional) sees the controller after each step.
template <typename OnStep>
std::vector<ClosedLoopSample> run_paper_loop(PcNmolController& controller, double duration,
                                             OnStep on_step,
                                             const WaveLoadFn& wave_load = nullptr) {
  PaperPlantConfig pc;
  pc.model = paper_model();
  pc.limits = controller.config().horizon.actuator;
  pc.wave_load = wave_load;
  PaperModelPlant plant(pc);
  plant.reset(Vector4::Zero());
  controller.reset();
  const double Ts = controller.config().horizon.period;
  std::vector<ClosedLoopSample> samples;
  Vector2 u_prev = Vector2::Zero();
  const int steps = static_cast<int>(duration / Ts + 0.5);
  for (int k = 0; k <= steps; ++k) {
    ClosedLoopSample s;
    s.t = k * Ts;
    s.x = plant.state();
    s.fins = plant.fins();
    s.out = controller.step({s.t, s.x, u_prev, &depth_step_reference()});
    s.u_cmd = s.out.u;
    on_step(controller, u_prev, s.out);
    samples.push_back(s);
    u_prev = slew_and_saturate(u_prev, s.out.u, pc.limits, Ts);
    if (!plant.advance(s.out.u, Ts)) break;
  }
  return samples;
}

// The soft QPs the active-set controller solved on the paper loop.
inline const std::vector<OwnedQp>& closed_loop_qps() {
  static const std::vector<OwnedQp> qps = [] {
    std::vector<OwnedQp> out;
    PcNmolController controller(paper_pc_nmol(QpBackend::kActiveSet));
    run_paper_loop(controller, 60.0,
                   [&](const PcNmolController& c, const Vector2&, const ControlOutput&) {
                     if (!c.last_step_solved_qp()) return;
                     const QpProblem p = c.last_qp();
                     out.push_back({p.E, p.F, p.M, p.gamma});
                   });
    return out;
  }();
  return qps;
}

// The soft QPs the active-set controller solved on the paper loop (the
// rows as PC-NMOL lays them out, with their soft range).
inline const std::vector<OwnedQp>& soft_closed_loop_qps() {
  static const std::vector<OwnedQp> qps = [] {
    std::vector<OwnedQp> out;
    PcNmolController controller(paper_pc_nmol(QpBackend::kActiveSet));
    run_paper_loop(controller, 60.0,
                   [&](const PcNmolController& c, const Vector2&, const ControlOutput&) {
                     if (c.last_step_solved_qp()) out.push_back(OwnedQp::copy_of(c.last_qp()));
                   });
    return out;
  }();
  return qps;
}

}  // namespace auvdive::testing
