// PC-NMOL: predictive control by online linearization of the nonlinear
// model (paper Sec. 2.2, Eq. 13-25). Each sample:
//
//   1. linearize the diving model about an estimate (Linearization),
//   2. condense the Np-step prediction Y = Psi x + Gamma u(k-1) + offset
//      + Theta dU (controllers/mpc/prediction.h),
//   3. build the cost 1/2 dU' E dU + F' dU of Eq. 21 and the bounds of
//      Eq. 17-19 (controllers/mpc/horizon.h),
//   4. take the unconstrained optimum -E^-1 F if it meets every bound,
//      otherwise solve one QP with the chosen backend,
//   5. apply the first move, u(k) = u(k-1) + du(k).
//
// The QP. Deflection and rate bounds are hard. Output bounds (depth in
// [depth_min, depth_max], |pitch| <= pitch_limit over the Np steps) are soft
// rows with the exact (L1) penalty soft_penalty (qp.h): one implicit slack
// per output row, costing soft_penalty per metre or radian of violation.
// The penalty is exact: the soft solution is the hard one whenever the hard
// problem is feasible and soft_penalty exceeds its largest output
// multiplier (tests/mpc/pc_nmol_test.cc checks this on the paper's closed
// loop, where the largest is about 1e2 against the default 1e4). Variables
// dU (2 Nu); rows in the order
//
//   8 Nu deflection and rate rows      (horizon.h order; hard)
//   output rows (soft):
//     rows of Theta up to the last zero one, each as Theta_r dU <=
//       y_max_r - free_r and -Theta_r dU <= free_r - y_min_r
//     then the remaining rows r0..2Np-1 as two blocks: Theta dU <=
//       y_max - free, then -Theta dU <= free - y_min
//
// Because CB = 0 the first step's output rows have Theta_r = 0: such a row
// is dropped when its bound holds; when it does not, it is kept (nothing
// can meet it), which makes the hard problem infeasible and the soft one
// `soft` with that row charged. Nothing divides by a zero row.
//
// Status of a step (ControlOutput): kUnconstrained (no QP), kOptimal (QP,
// every bound met), kSoft (QP, output bounds relaxed; max_violation is the
// largest output violation of the plan, in m or rad), kApproximate (the
// QP backend hit its cap; max_violation is the largest violation of any
// bound by the plan), kInfeasible (the deflection and rate bounds
// contradict each other: a rate-limited move toward the limits is
// applied), kFallback (non-finite estimate, input or reference: the
// previous plan's next move is applied; or Hildreth stopped at its cap or
// returned a plan that breaks a deflection or rate row by more than the
// active-set tolerance: that plan is discarded and the exact active-set
// backend's plan of the same QP is applied instead). Hildreth's plans at
// the cap are replaced even when they meet the hard rows: on the paper
// scenario, applying those (plain steps, shifted warm start) gave 528
// output-bound violations and a depth RMSE after settling of 1.5 m,
// against none and 1e-4 m with the exact plans.
//
// Hildreth's warm start: the previous sample's multipliers, each moved one
// step along the horizon (the multiplier of move i+1's rows starts move i's,
// that of output step j+1's rows output step j's; the last move and the
// last output step keep their own), since the plan of sample k+1 continues
// the plan of sample k one step later.
// The applied input is always inside the deflection limits and one move of
// u(k-1) away (clamped, a no-op for exact solutions).
#pragma once

#include <memory>

#include "controllers/interfaces.h"
#include "controllers/mpc/horizon.h"
#include "controllers/mpc/prediction.h"
#include "controllers/mpc/qp.h"

namespace auvdive {

struct PcNmolConfig {
  DiveModel model;      // prediction model (Ts must equal horizon.period)
  HorizonSpec horizon;  // Np, Nu, weights, bounds, period
  QpBackend qp_solver = QpBackend::kActiveSet;
  // paper: A + dg/dx at the previous sample's estimate, no offset (as
  // printed); taylor and quasi-lpv: about the current estimate.
  Linearization linearization = Linearization::kPaper;
  int hildreth_max_iterations = 200;
  double hildreth_tolerance = 1e-8;
  double hildreth_relaxation = 1.0;  // SOR omega in (0, 2); 1 is the paper's step
  bool hildreth_polish = true;       // HildrethSettings::polish (false: the paper's sweeps alone)
  // Start Hildreth from the previous sample's multipliers (when that sample
  // solved a QP), shifted one step along the horizon, instead of from zero.
  bool hildreth_warm_start = true;
  double soft_penalty = 1e4;  // exact L1 penalty per m or rad of output violation
  // The pitch rows' weight relative to the depth rows' (Q = output_weight
  // diag(1, pitch_weight_scale) per step; 1 is the paper's Q = q I).
  double pitch_weight_scale = 1.0;
};

// Parses "active-set" and "hildreth" (the scenario's controller.qp_solver);
// returns false on anything else.
class PcNmolController final : public Controller {
 public:
  // Throws std::invalid_argument naming the field of a bad configuration.
  explicit PcNmolController(PcNmolConfig config);
  std::string name() const override { return "pc-nmol"; }
  void reset() override;
  // Throws std::invalid_argument only if in.reference is null.
  ControlOutput step(const ControlInput& in) override;

  const PcNmolConfig& config() const { return cfg_; }

  // Offset-free use (controllers/mpc/offset_free_pc_nmol.h): the state
  // increments of a disturbance forecast, column i entering x(k+i+1) (at
  // least Np columns), are run through the step's linearized transition
  // and added to the free response of every following step(). The matrix
  // must outlive those steps. nullptr (the default) predicts with no
  // disturbance, as the paper does. Throws std::invalid_argument for fewer
  // than Np columns.
  void set_disturbance_forecast(const Eigen::Matrix<double, 4, Eigen::Dynamic>* increments);

  // What the last step built (valid until the next step or reset).
  // The condensed prediction about the linearization point.
  const CondensedPrediction& prediction() const { return pred_; }
  // The free response Psi x + Gamma u(k-1) + offset and the stacked reference.
  const Eigen::VectorXd& free_response() const { return free_; }
  const Eigen::VectorXd& stacked_reference() const { return y_ref_; }
  // The QP of the last step as laid out above (soft output rows).
  QpProblem last_qp() const;
  // The paper's hard QP of the same step: the same rows, all hard (zero
  // rows whose bound fails make it infeasible).
  QpProblem last_hard_qp() const;
  // Whether the last step needed the QP (false: unconstrained, infeasible or fallback).
  bool last_step_solved_qp() const { return qp_solved_; }
  // The plan dU of the last step (2 Nu).
  const Eigen::VectorXd& plan() const { return plan_; }
  // Index of the first output row, number of rows, of the last QP.
  int first_output_row() const { return num_input_rows_; }
  int num_rows() const { return rows_; }

 private:
  // Fills the output rows from Theta and the free response.
  void build_output_rows();
  // Largest violation of the plan dU: of the hard rows and of the output rows.
  // (Leaves M dU - gamma of every row in row_values_.)
  void plan_violations(const Eigen::Ref<const Eigen::VectorXd>& dU, double* input_violation,
                       double* output_violation);
  ControlOutput fallback(const ControlInput& in);
  // The warm start of this step's QP from the remembered multipliers
  // (shifted one step, see above) into dual_start_.
  void shifted_dual_start();
  // Remembers the multipliers of this step's QP by row meaning.
  void remember_multipliers(const Eigen::VectorXd& multipliers);

  PcNmolConfig cfg_;
  HorizonSpec spec_;
  std::unique_ptr<QpSolver> solver_;
  std::unique_ptr<QpSolver> exact_;  // active-set, when solver_ is Hildreth
  int num_moves_ = 0;                // 2 Nu
  int num_input_rows_ = 0;           // 8 Nu

  // Per-step buffers, sized once in the constructor.
  CondensedPrediction pred_;
  Eigen::VectorXd free_, y_ref_, y_min_, y_max_;
  Eigen::MatrixXd E_;           // 2 (Q Theta'Theta + R), 2 Nu square
  Eigen::VectorXd F_;           // 2 Q Theta' (free - ref)
  Eigen::MatrixXd chol_;        // factor of E, for the unconstrained optimum
  Eigen::MatrixXd M_;           // rows at capacity, 2 Nu columns
  Eigen::VectorXd gamma_;       // capacity
  Eigen::VectorXd eta_;         // unconstrained optimum
  Eigen::VectorXd row_values_;  // M dU - gamma (capacity)
  Eigen::VectorXd row_norm2_;   // squared row norms of Theta
  Eigen::VectorXd plan_;        // dU of the last step
  QpResult qp_result_;
  QpResult exact_result_;
  // Per output row of the QP (index r - num_input_rows_): which stacked
  // output (0 .. 2 Np - 1) and side (0: upper bound, 1: lower) it bounds.
  Eigen::VectorXi row_output_, row_side_;
  // The previous QP's multipliers by meaning: 8 Nu input rows, and
  // 2 x 2 Np output rows (upper, lower; zero where no row was built).
  Eigen::VectorXd input_multipliers_;
  Eigen::MatrixXd output_multipliers_;
  int rows_ = 0;  // rows of the last QP
  bool qp_solved_ = false;
  bool plan_valid_ = false;
  bool have_previous_ = false;
  bool qp_solved_previous_ = false;
  Eigen::VectorXd dual_start_;
  Vector4 x_previous_ = Vector4::Zero();
  const Eigen::Matrix<double, 4, Eigen::Dynamic>* forecast_ = nullptr;
};

}  // namespace auvdive
