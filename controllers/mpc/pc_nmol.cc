#include "controllers/mpc/pc_nmol.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "controllers/mpc/active_set.h"

namespace auvdive {
namespace {

// Rows of the unconstrained optimum may exceed their bound by this much
// (relative to 1 + |gamma|) and still count as met: the active-set
// backend's own feasibility tolerance.
constexpr double kRowTolerance = 1e-9;
// An output violation above this (m or rad) after an optimal QP means the
// output bounds were relaxed: the step is `soft`.
constexpr double kSoftThreshold = 1e-6;

// The step status of a QP result whose plan meets every hard row, and the
// violation it reports.
SolveStatus qp_step_status(QpStatus status, double input_violation, double output_violation,
                           double* max_violation) {
  *max_violation = std::max(input_violation, output_violation);
  switch (status) {
    case QpStatus::kOptimal:
      if (output_violation > kSoftThreshold) {
        *max_violation = output_violation;
        return SolveStatus::kSoft;
      }
      return SolveStatus::kOptimal;
    case QpStatus::kApproximate:
      return SolveStatus::kApproximate;
    case QpStatus::kInfeasible:
      return SolveStatus::kInfeasible;
  }
  return SolveStatus::kApproximate;
}

}  // namespace

PcNmolController::PcNmolController(PcNmolConfig config)
    : cfg_(std::move(config)), spec_(cfg_.horizon) {
  // Validate everything a step relies on.
  validate_horizon(spec_);
  validate_prediction_settings("pc-nmol", cfg_.model, spec_.period, cfg_.soft_penalty);
  HildrethSettings hildreth;
  hildreth.max_iterations = cfg_.hildreth_max_iterations;
  hildreth.tolerance = cfg_.hildreth_tolerance;
  hildreth.relaxation = cfg_.hildreth_relaxation;
  hildreth.polish = cfg_.hildreth_polish;
  if (hildreth.max_iterations < 1) {
    throw std::invalid_argument("pc-nmol: hildreth_max_iterations must be at least 1");
  }
  if (!(hildreth.tolerance > 0.0) || !std::isfinite(hildreth.tolerance)) {
    throw std::invalid_argument("pc-nmol: hildreth_tolerance must be positive");
  }
  if (!(hildreth.relaxation > 0.0 && hildreth.relaxation < 2.0)) {
    throw std::invalid_argument("pc-nmol: hildreth_relaxation must be in (0, 2)");
  }
  if (!(cfg_.pitch_weight_scale > 0.0) || !std::isfinite(cfg_.pitch_weight_scale)) {
    throw std::invalid_argument("pc-nmol: pitch_weight_scale must be finite and positive");
  }
  solver_ = make_qp_solver(cfg_.qp_solver, hildreth);
  if (cfg_.qp_solver == QpBackend::kHildreth) exact_ = std::make_unique<ActiveSetSolver>();

  // Size every buffer once.
  const int Np = spec_.horizon, Nu = spec_.control_horizon;
  num_moves_ = 2 * Nu;
  num_input_rows_ = num_input_rows(spec_);
  const int max_rows = num_input_rows_ + 4 * Np;
  pred_.resize(Np, Nu);
  free_.setZero(2 * Np);
  y_ref_.setZero(2 * Np);
  y_min_.resize(2 * Np);
  y_max_.resize(2 * Np);
  stack_output_bounds(spec_, y_min_, y_max_);
  E_.setZero(num_moves_, num_moves_);
  F_.setZero(num_moves_);
  chol_.setZero(num_moves_, num_moves_);
  M_.setZero(max_rows, num_moves_);
  gamma_.setZero(max_rows);
  eta_.setZero(num_moves_);
  row_values_.setZero(max_rows);
  row_norm2_.setZero(2 * Np);
  plan_.setZero(num_moves_);
  qp_result_.x.setZero(num_moves_);
  qp_result_.multipliers.setZero(max_rows);
  exact_result_.x.setZero(num_moves_);
  exact_result_.multipliers.setZero(max_rows);
  row_output_.setZero(4 * Np);
  row_side_.setZero(4 * Np);
  input_multipliers_.setZero(num_input_rows_);
  output_multipliers_.setZero(2, 2 * Np);
  dual_start_.setZero(max_rows);

  // The part that never changes: the deflection and rate rows.
  input_constraint_matrix(spec_, M_.topRows(num_input_rows_));
  reset();
}

void PcNmolController::reset() {
  have_previous_ = false;
  qp_solved_previous_ = false;
  plan_valid_ = false;
  qp_solved_ = false;
  plan_.setZero();
  rows_ = 0;
}

void PcNmolController::set_disturbance_forecast(
    const Eigen::Matrix<double, 4, Eigen::Dynamic>* increments) {
  if (increments != nullptr && increments->cols() < spec_.horizon) {
    throw std::invalid_argument("pc-nmol: the disturbance forecast is shorter than the horizon");
  }
  forecast_ = increments;
}

QpProblem PcNmolController::last_qp() const {
  QpProblem p{E_, F_, M_.topRows(rows_), gamma_.head(rows_)};
  p.soft_begin = std::min(num_input_rows_, rows_);
  p.soft_end = rows_;
  p.soft_penalty = cfg_.soft_penalty;
  return p;
}

QpProblem PcNmolController::last_hard_qp() const {
  return QpProblem{E_, F_, M_.topRows(rows_), gamma_.head(rows_)};
}

void PcNmolController::build_output_rows() {
  const Eigen::MatrixXd& Theta = pred_.Theta;
  const int outputs = spec_.num_outputs(), nm = num_moves_;
  // Squared row norms of Theta, column by column. A row counts as zero when
  // it is negligible next to the whole matrix (no row is ever divided by,
  // but Hildreth skips such rows too).
  row_norm2_ = Theta.col(0).cwiseAbs2();
  for (int j = 1; j < nm; ++j) row_norm2_ += Theta.col(j).cwiseAbs2();
  const double zero_row = 1e-24 * std::max(row_norm2_.sum(), 1e-300);
  // Rows from `first` on are all nonzero (here: every step but the first).
  int first = outputs;
  while (first > 0 && row_norm2_[first - 1] > zero_row) --first;

  // Rows before `first`, one at a time: a zero row is dropped when its
  // bound holds and kept (only the penalty can meet it) when it does not.
  int r = num_input_rows_;
  for (int k = 0; k < first; ++k) {
    const bool zero = row_norm2_[k] <= zero_row;
    for (int side = 0; side < 2; ++side) {
      const double bound = side == 0 ? y_max_[k] - free_[k] : free_[k] - y_min_[k];
      if (zero && bound >= 0.0) continue;
      const double sign = zero ? 0.0 : (side == 0 ? 1.0 : -1.0);
      for (int j = 0; j < nm; ++j) M_(r, j) = sign * Theta(k, j);
      gamma_[r] = bound;
      row_output_[r - num_input_rows_] = k;
      row_side_[r - num_input_rows_] = side;
      ++r;
    }
  }
  // The rest as two blocks: Theta dU <= y_max - free, then -Theta dU <= free - y_min.
  const int count = outputs - first;
  M_.block(r, 0, count, nm) = Theta.bottomRows(count);
  gamma_.segment(r, count) = y_max_.tail(count) - free_.tail(count);
  for (int c = 0; c < count; ++c) {
    row_output_[r + c - num_input_rows_] = first + c;
    row_side_[r + c - num_input_rows_] = 0;
  }
  r += count;
  M_.block(r, 0, count, nm) = -Theta.bottomRows(count);
  gamma_.segment(r, count) = free_.tail(count) - y_min_.tail(count);
  for (int c = 0; c < count; ++c) {
    row_output_[r + c - num_input_rows_] = first + c;
    row_side_[r + c - num_input_rows_] = 1;
  }
  r += count;
  rows_ = r;
}

void PcNmolController::plan_violations(const Eigen::Ref<const Eigen::VectorXd>& dU,
                                       double* input_violation, double* output_violation) {
  // Every row's M dU - gamma in one product.
  constraint_residual(M_.topRows(rows_), dU.data(), gamma_.head(rows_), row_values_.head(rows_));
  *input_violation = std::max(0.0, row_values_.head(num_input_rows_).maxCoeff());
  *output_violation =
      rows_ > num_input_rows_
          ? std::max(0.0, row_values_.segment(num_input_rows_, rows_ - num_input_rows_).maxCoeff())
          : 0.0;
}

void PcNmolController::shifted_dual_start() {
  const int Nu = spec_.control_horizon, outputs = spec_.num_outputs();
  for (int i = 0; i < Nu; ++i) {
    const int from = std::min(i + 1, Nu - 1);
    dual_start_.segment<8>(8 * i) = input_multipliers_.segment<8>(8 * from);
  }
  for (int r = num_input_rows_; r < rows_; ++r) {
    const int k = row_output_[r - num_input_rows_];
    const int from = k + 2 < outputs ? k + 2 : k;  // y(k+2) of the old plan is y(k+1) now
    dual_start_[r] = output_multipliers_(row_side_[r - num_input_rows_], from);
  }
}

void PcNmolController::remember_multipliers(const Eigen::VectorXd& multipliers) {
  input_multipliers_ = multipliers.head(num_input_rows_);
  output_multipliers_.setZero();
  for (int r = num_input_rows_; r < rows_; ++r) {
    output_multipliers_(row_side_[r - num_input_rows_], row_output_[r - num_input_rows_]) =
        multipliers[r];
  }
}

ControlOutput PcNmolController::fallback(const ControlInput& in) {
  ControlOutput out;
  out.status = SolveStatus::kFallback;
  if (!in.u_prev.allFinite()) {
    out.u.setZero();
  } else {
    Vector2 target = in.u_prev;
    if (plan_valid_ && spec_.control_horizon >= 2) target += plan_.segment<2>(2);
    out.u = safe_input(spec_, in.u_prev, target);
  }
  plan_valid_ = false;
  qp_solved_ = false;
  return out;
}

ControlOutput PcNmolController::step(const ControlInput& in) {
  if (in.reference == nullptr) throw std::invalid_argument("pc-nmol: step without a reference");
  qp_solved_ = false;
  if (!in.x_hat.allFinite() || !in.u_prev.allFinite()) return fallback(in);
  // The previous sample's multipliers serve as a warm start only if that
  // sample solved a QP (and, checked below, had the same rows).
  const bool previous_qp = qp_solved_previous_;
  qp_solved_previous_ = false;
  const DiveModel& model = cfg_.model;
  const Vector2& u_prev = in.u_prev;

  // 1. Linearize: the paper's Jacobian at the previous sample's estimate,
  //    the other forms about the current one.
  const bool use_previous = cfg_.linearization == Linearization::kPaper && have_previous_;
  const Vector4 x_lin = use_previous ? x_previous_ : in.x_hat;
  x_previous_ = in.x_hat;
  have_previous_ = true;
  const AffineStep lin = model.linearize(x_lin, cfg_.linearization);

  // 2. Condense the prediction; free response and reference preview.
  condense_prediction(lin, model.B, model.C, &pred_);
  auvdive::free_response(pred_, in.x_hat, u_prev, free_);
  if (forecast_ != nullptr) {  // the disturbance's response through the same transition
    Vector4 e = Vector4::Zero();
    for (int i = 0; i < spec_.horizon; ++i) {
      e = lin.A * e + forecast_->col(i);
      free_.segment<2>(2 * i).noalias() += model.C * e;
    }
  }
  stack_reference(spec_, *in.reference, in.t, y_ref_);
  if (!y_ref_.allFinite() || !free_.allFinite()) return fallback(in);

  // Hard bounds that no plan can meet: a rate-limited move toward the limits.
  if (!input_bounds_feasible(spec_, u_prev)) {
    ControlOutput out;
    out.status = SolveStatus::kInfeasible;
    out.u = safe_input(spec_, u_prev, u_prev);
    const Vector2 limit = spec_.actuator.deflection_limit();
    out.max_violation = std::max(0.0, (u_prev.cwiseAbs() - limit).maxCoeff() - spec_.move_limit());
    plan_valid_ = false;
    return out;
  }

  // 3. Cost of Eq. 21: E = 2 (q Theta'Theta + r I), F = 2 q Theta' (free - ref).
  const Eigen::MatrixXd& Theta = pred_.Theta;
  const double q = spec_.output_weight, r = spec_.input_weight;
  free_ -= y_ref_;  // tracking error of the free response (restored below)
  if (cfg_.pitch_weight_scale != 1.0) {
    // Q = q diag(1, s, 1, s, ...): the same sums with the pitch rows scaled
    const double s = cfg_.pitch_weight_scale;
    const int outputs = spec_.num_outputs();
    for (int a = 0; a < num_moves_; ++a) {
      for (int b = 0; b <= a; ++b) {
        double sum = 0.0;
        for (int i = 0; i < outputs; ++i) {
          sum += (i % 2 == 1 ? s : 1.0) * Theta(i, a) * Theta(i, b);
        }
        const double e = 2.0 * q * sum + (a == b ? 2.0 * r : 0.0);
        E_(a, b) = e;
        E_(b, a) = e;
      }
      double f = 0.0;
      for (int i = 0; i < outputs; ++i) f += (i % 2 == 1 ? s : 1.0) * Theta(i, a) * free_[i];
      F_[a] = 2.0 * q * f;
    }
  }
  for (int a = 0; a < num_moves_ && cfg_.pitch_weight_scale == 1.0; ++a) {
    for (int b = 0; b <= a; ++b) {
      const double e = 2.0 * q * Theta.col(a).dot(Theta.col(b)) + (a == b ? 2.0 * r : 0.0);
      E_(a, b) = e;
      E_(b, a) = e;
    }
    F_[a] = 2.0 * q * Theta.col(a).dot(free_);
  }
  free_ += y_ref_;

  // 4. Constraint rows: deflection and rate bounds, then output bounds.
  input_constraint_bounds(spec_, u_prev, gamma_.head(num_input_rows_));
  build_output_rows();

  // 5. The unconstrained optimum eta = -E^-1 F, if it meets every bound.
  chol_ = E_;
  cholesky_in_place(chol_);               // positive definite: input_weight > 0
  for (int j = 0; j < num_moves_; ++j) {  // L y = -F
    double s = -F_[j];
    for (int k = 0; k < j; ++k) s -= chol_(j, k) * eta_[k];
    eta_[j] = s / chol_(j, j);
  }
  for (int j = num_moves_ - 1; j >= 0; --j) {  // L' eta = y
    double s = eta_[j];
    for (int k = j + 1; k < num_moves_; ++k) s -= chol_(k, j) * eta_[k];
    eta_[j] = s / chol_(j, j);
  }
  double input_violation = 0.0, output_violation = 0.0;
  plan_violations(eta_, &input_violation, &output_violation);
  bool unconstrained_ok = true;
  for (int row = 0; row < rows_ && unconstrained_ok; ++row) {
    unconstrained_ok = row_values_[row] <= kRowTolerance * (1.0 + std::abs(gamma_[row]));
  }

  ControlOutput out;
  if (unconstrained_ok) {
    plan_ = eta_;
    out.status = SolveStatus::kUnconstrained;
  } else {
    // 6. One QP with soft output rows, warm-started (Hildreth) from the
    //    previous sample's multipliers shifted one step along the horizon.
    QpProblem qp = last_qp();
    if (cfg_.hildreth_warm_start && previous_qp) {
      shifted_dual_start();
      qp.dual_start = &dual_start_;
    }
    solver_->solve(qp, &qp_result_);
    qp_solved_ = true;
    plan_ = qp_result_.x;
    out.iterations = qp_result_.iterations;
    plan_violations(plan_, &input_violation, &output_violation);
    bool breaks_hard_row = false;
    for (int row = 0; row < num_input_rows_ && !breaks_hard_row; ++row) {
      breaks_hard_row = row_values_[row] > kRowTolerance * (1.0 + std::abs(gamma_[row]));
    }
    if (exact_ != nullptr && (breaks_hard_row || qp_result_.status != QpStatus::kOptimal)) {
      // Hildreth stopped at its cap (or its plan breaks a deflection or
      // rate row): its plan is not applied, the exact one is.
      exact_->solve(qp, &exact_result_);
      plan_ = exact_result_.x;
      plan_violations(plan_, &input_violation, &output_violation);
      out.status = SolveStatus::kFallback;
      out.max_violation = std::max(input_violation, output_violation);
      remember_multipliers(exact_result_.multipliers);
    } else {
      remember_multipliers(qp_result_.multipliers);
      out.status =
          qp_step_status(qp_result_.status, input_violation, output_violation, &out.max_violation);
    }
  }
  plan_valid_ = true;
  qp_solved_previous_ = qp_solved_;

  // 7. Apply the first move, inside the deflection and rate limits.
  out.u = safe_input(spec_, u_prev, u_prev + plan_.head<2>());
  return out;
}

}  // namespace auvdive
