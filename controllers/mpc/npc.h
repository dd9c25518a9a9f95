// NPC: the nonlinear predictive controller the paper compares PC-NMOL with
// (paper Sec. 4): the same horizon, cost, weights and bounds as PC-NMOL
// (controllers/mpc/horizon.h), but the prediction iterates the full
// nonlinear model x(i+1) = A x(i) + g(x(i)) + B u(i) over Np steps, and the
// resulting nonlinear program is solved by sequential quadratic programming
// (NLopt's SLSQP) every sample.
//
// The program. Variables dU = [du(k); ...; du(k+Nu-1)] (2 Nu), inputs
// u(k+i) = u(k-1) + du(k) + ... + du(k+min(i, Nu-1)) (held after the last
// move), and
//
//   minimize   output_weight |Y(dU) - Y_ref|^2 + input_weight |dU|^2    (Eq. 21)
//   subject to |du_e| <= rate_limit Ts                  (variable bounds)
//              |u_e(k+i)| <= limit_e, i < Nu            (linear rows)
//              y_min <= Y(dU) <= y_max                  (nonlinear rows)
//
// with exact gradients of cost and rows by forward sensitivities:
// S(i+1) = (A + dg/dx(x(i))) S(i) + B du(i)/dU, dY/dU = C S.
//
// Output bounds. First SLSQP treats them as hard rows. If that program is
// infeasible (SLSQP: "inequality constraints incompatible", or a returned
// plan that breaks an output bound beyond tolerance), the step is solved
// again with PC-NMOL's soft treatment: one slack s_r >= 0 per predicted
// output, y_r - s_r <= y_max_r, y_min_r - y_r - s_r <= 0, costing
// soft_penalty * sum s_r, which is exactly PC-NMOL's L1 penalty on the
// output rows (qp.h). Outputs that no plan can change (y(k+1), because
// CB = 0) are left out of the rows, as PC-NMOL drops them; if they break a
// bound the step is `soft` with that violation.
//
// Screening. SLSQP's cost grows with the number of variables, and a slack
// per output row (58 at Np = 30) made the soft program 70 times dearer
// than the hard one. The soft program first gets slacks only for the rows
// that the hard program's iterate breaks or comes within a quarter of the
// channel's range of (the others stay hard). If at its solution no hard
// row is active, that solution satisfies the full soft program's KKT
// conditions too (an inactive row's slack is optimally zero); otherwise
// the full soft program is solved from it.
//
// Limits. max_iterations caps NLopt's evaluations of the cost (maxeval;
// SLSQP evaluates it once per iteration plus once per extra line-search
// step), max_time caps the wall time of one SLSQP call (maxtime, 0: none).
// Each of the two programs gets the full budget; the soft one runs only
// when the hard one fails. A time limit makes results depend on the
// machine's load, so the default is none: the evaluation cap bounds each
// solve and logs are reproducible.
//
// Status (ControlOutput): kOptimal (SLSQP converged, every bound holds to
// tolerance), kSoft (output bounds relaxed; max_violation in m or rad),
// kApproximate (evaluation or time cap reached with every hard bound
// within tolerance), kInfeasible (u(k-1) lies beyond the deflection limits
// by more than one move: a rate-limited move toward them is applied),
// kFallback (an NLopt exception, a non-finite value or a deflection or
// rate bound broken beyond tolerance: the previous plan's next move is
// applied, or the input held once that plan is used up). The applied input
// is always inside the deflection limits and one move of u(k-1) away.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "controllers/interfaces.h"
#include "controllers/mpc/horizon.h"

namespace nlopt {
class opt;
}

namespace auvdive {

struct NpcConfig {
  DiveModel model;            // prediction model f (Ts must equal horizon.period)
  HorizonSpec horizon;        // Np, Nu, weights, bounds, period
  double soft_penalty = 1e4;  // exact L1 penalty per m or rad of output violation

  int max_iterations = 50;  // NLopt maxeval per program
  double max_time = 0.0;    // NLopt maxtime per program [s]; 0: no limit
  // Relative tolerance on the cost (NLopt ftol_rel), and the absolute
  // tolerance (m, rad) within which a bound counts as met.
  double tolerance = 1e-6;
  bool force_failure = false;  // testing: every solve stops with nlopt::forced_stop
};

// The nonlinear prediction over the horizon for given moves, with its
// sensitivity: what NPC evaluates at every SLSQP iterate.
struct NonlinearPrediction {
  Eigen::VectorXd Y;                              // 2 Np outputs [depth, pitch] at k+1..k+Np
  Eigen::MatrixXd dYdU;                           // 2 Np x 2 Nu
  Eigen::Matrix<double, 4, Eigen::Dynamic> dxdU;  // scratch: dx(i)/dU
};

// Iterates the full model from x over the horizon with the inputs that dU
// implies from u_prev (held after the last move), and propagates
// dx/dU through A + dg/dx. `out` is resized as needed.
void predict_nonlinear(const DiveModel& model, const HorizonSpec& spec, const Vector4& x,
                       const Vector2& u_prev, const Eigen::Ref<const Eigen::VectorXd>& dU,
                       NonlinearPrediction* out);

class NpcController final : public Controller {
 public:
  // Throws std::invalid_argument naming the field of a bad configuration.
  explicit NpcController(NpcConfig config);
  ~NpcController() override;
  std::string name() const override { return "npc"; }
  void reset() override;
  // Throws std::invalid_argument only if in.reference is null.
  ControlOutput step(const ControlInput& in) override;

  const NpcConfig& config() const { return cfg_; }

  // The cost of Eq. 21 at dU for the last step's estimate, input and
  // reference, and (if grad is non-null, size 2 Nu) its exact gradient.
  double cost(const Eigen::Ref<const Eigen::VectorXd>& dU, Eigen::VectorXd* grad = nullptr);
  // The hard rows c(dU) <= 0 of the last step (deflection rows, then the
  // output rows) and, if jac is non-null, their exact Jacobian (rows x 2 Nu).
  Eigen::VectorXd constraints(const Eigen::Ref<const Eigen::VectorXd>& dU,
                              Eigen::MatrixXd* jac = nullptr);

  // The plan dU of the last step (2 Nu); after a fallback the previous
  // plan shifted by one move.
  const Eigen::VectorXd& plan() const { return plan_; }
  // Whether the last step needed the soft program.
  bool last_step_soft() const { return soft_used_; }
  // Which exception or check sent the last step to the fallback ("" if none).
  const std::string& last_failure() const { return failure_; }

 private:
  // Everything one SLSQP callback needs, cached per iterate.
  void evaluate(const double* dU);
  // One SLSQP program (hard or soft) from `start`; returns false on an
  // NLopt exception (failure_ says which), leaving the iterate in `x`.
  bool solve_program(nlopt::opt& o, std::vector<double>* x, int* evaluations, bool* capped);
  // Bounds, cost, rows and limits of a program (soft: slacks after the moves).
  void configure_program(nlopt::opt& o, bool soft);
  // Largest violation of the deflection and rate bounds and of the output
  // bounds for the plan dU.
  void plan_violations(const Eigen::Ref<const Eigen::VectorXd>& dU, double* input_violation,
                       double* output_violation);
  ControlOutput fallback(const Vector2& u_prev, const std::string& why);

  friend struct NpcCallbacks;
  struct Programs;  // the two NLopt programs (hard and soft output rows)
  std::unique_ptr<Programs> programs_;

  NpcConfig cfg_;
  HorizonSpec spec_;
  int num_moves_ = 0;             // 2 Nu
  Matrix2 CB_ = Matrix2::Zero();  // C B: zero rows mean y(k+1) does not depend on dU
  // Output rows that depend on dU (index into Y), and rows in the programs.
  std::vector<int> free_outputs_;
  int num_deflection_rows_ = 0;  // 4 Nu
  // Per free output: its slack's index among the soft program's slacks,
  // or -1 for a row kept hard.
  std::vector<int> slack_of_;

  // The step's data.
  Vector4 x_ = Vector4::Zero();
  Vector2 u_prev_ = Vector2::Zero();
  Eigen::VectorXd y_ref_, y_min_, y_max_;
  // The evaluation cache.
  NonlinearPrediction pred_;
  Eigen::VectorXd cached_dU_;
  bool cache_valid_ = false;

  Eigen::VectorXd plan_;
  bool plan_valid_ = false;
  bool soft_used_ = false;
  std::string failure_;
};

}  // namespace auvdive
