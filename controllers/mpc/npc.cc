#include "controllers/mpc/npc.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <nlopt.hpp>
#include <stdexcept>

namespace auvdive {
namespace {

// A bound met to within this (m or rad) never counts as broken, whatever
// the configured tolerance (which may be 0).
constexpr double kMinFeasibilityTolerance = 1e-9;

}  // namespace

void predict_nonlinear(const DiveModel& model, const HorizonSpec& spec, const Vector4& x0,
                       const Vector2& u_prev, const Eigen::Ref<const Eigen::VectorXd>& dU,
                       NonlinearPrediction* out) {
  const int Np = spec.horizon, Nu = spec.control_horizon, nm = 2 * Nu;
  out->Y.resize(2 * Np);
  out->dYdU.resize(2 * Np, nm);
  out->dxdU.setZero(4, nm);
  Vector4 x = x0;
  Vector2 u = u_prev;
  for (int i = 0; i < Np; ++i) {
    // The input over [k+i, k+i+1): one more move while i < Nu, then held.
    const int last_move = std::min(i, Nu - 1);
    if (i < Nu) u += dU.segment<2>(2 * i);
    // Sensitivity first (the Jacobian is taken at x(i)): every move up to
    // the current one adds B to its columns.
    const Matrix4 J = model.A + model.g_jacobian(x);
    out->dxdU = J * out->dxdU;
    for (int j = 0; j <= last_move; ++j) out->dxdU.middleCols<2>(2 * j) += model.B;
    x = model.step(x, u);
    out->Y.segment<2>(2 * i) = model.C * x;
    out->dYdU.middleRows<2>(2 * i) = model.C * out->dxdU;
  }
}

// The two programs, built once: the same cost and deflection rows, output
// rows hard (dU only) or soft (dU and one slack per free output).
struct NpcController::Programs {
  nlopt::opt hard;
  nlopt::opt soft;
};

// NLopt's C-style callbacks, with the controller as their data.
struct NpcCallbacks {
  static double hard_cost(unsigned n, const double* x, double* grad, void* data) {
    auto* c = static_cast<NpcController*>(data);
    if (c->cfg_.force_failure) throw nlopt::forced_stop();
    c->evaluate(x);
    return cost_with_gradient(c, static_cast<int>(n), grad);
  }
  static double soft_cost(unsigned n, const double* x, double* grad, void* data) {
    auto* c = static_cast<NpcController*>(data);
    if (c->cfg_.force_failure) throw nlopt::forced_stop();
    c->evaluate(x);
    // (tracking cost + rho * sum of the slacks) / rho: the same minimizer,
    // slack gradients of 1. Unscaled, the 1e4 slack gradients next to the
    // small curvature in dU leave SLSQP roundoff-limited (mode 8) on most
    // soft steps.
    const double rho = c->cfg_.soft_penalty;
    double f = cost_with_gradient(c, static_cast<int>(n), grad) / rho;
    if (grad != nullptr) {
      for (int j = 0; j < c->num_moves_; ++j) grad[j] /= rho;
    }
    for (unsigned k = c->num_moves_; k < n; ++k) {
      f += x[k];
      if (grad != nullptr) grad[k] = 1.0;
    }
    return f;
  }
  // The tracking cost and its gradient over the moves (slack entries zero).
  static double cost_with_gradient(NpcController* c, int n, double* grad) {
    const NpcController& k = *c;
    const double q = k.spec_.output_weight, r = k.spec_.input_weight;
    const Eigen::VectorXd& Y = k.pred_.Y;
    double f = 0.0;
    for (Eigen::Index i = 0; i < Y.size(); ++i) {
      const double e = Y[i] - k.y_ref_[i];
      f += q * e * e;
    }
    for (int j = 0; j < k.num_moves_; ++j) f += r * k.cached_dU_[j] * k.cached_dU_[j];
    if (grad != nullptr) {
      for (int j = 0; j < k.num_moves_; ++j) {
        double g = 2.0 * r * k.cached_dU_[j];
        for (Eigen::Index i = 0; i < Y.size(); ++i) {
          g += 2.0 * q * k.pred_.dYdU(i, j) * (Y[i] - k.y_ref_[i]);
        }
        grad[j] = g;
      }
      for (int j = k.num_moves_; j < n; ++j) grad[j] = 0.0;
    }
    return f;
  }
  // Rows c(x) <= 0: deflection rows, then two output rows per free output
  // (upper, lower), each minus its slack in the soft program.
  static void rows(unsigned m, double* result, unsigned n, const double* x, double* grad,
                   void* data) {
    auto* c = static_cast<NpcController*>(data);
    if (c->cfg_.force_failure) throw nlopt::forced_stop();
    c->evaluate(x);
    const NpcController& k = *c;
    const int nm = k.num_moves_;
    const bool soft = static_cast<int>(n) > nm;
    if (grad != nullptr) std::fill(grad, grad + static_cast<size_t>(m) * n, 0.0);
    // Deflection rows: u_e(k+i) = u_prev_e + sum_{j<=i} du_e(j) within +-limit_e.
    const Vector2 limit = k.spec_.actuator.deflection_limit();
    int row = 0;
    for (int i = 0; i < k.spec_.control_horizon; ++i) {
      for (int e = 0; e < 2; ++e) {
        double u = k.u_prev_[e];
        for (int j = 0; j <= i; ++j) u += x[2 * j + e];
        result[row] = u - limit[e];
        result[row + 1] = -u - limit[e];
        if (grad != nullptr) {
          for (int j = 0; j <= i; ++j) {
            grad[row * n + 2 * j + e] = 1.0;
            grad[(row + 1) * n + 2 * j + e] = -1.0;
          }
        }
        row += 2;
      }
    }
    // Output rows.
    for (size_t s = 0; s < k.free_outputs_.size(); ++s) {
      const int o = k.free_outputs_[s];
      const double y = k.pred_.Y[o];
      const int slack_index = soft ? k.slack_of_[s] : -1;
      const double slack = slack_index >= 0 ? x[nm + slack_index] : 0.0;
      result[row] = y - k.y_max_[o] - slack;
      result[row + 1] = k.y_min_[o] - y - slack;
      if (grad != nullptr) {
        for (int j = 0; j < nm; ++j) {
          grad[row * n + j] = k.pred_.dYdU(o, j);
          grad[(row + 1) * n + j] = -k.pred_.dYdU(o, j);
        }
        if (slack_index >= 0) {
          grad[row * n + nm + slack_index] = -1.0;
          grad[(row + 1) * n + nm + slack_index] = -1.0;
        }
      }
      row += 2;
    }
  }
};

NpcController::NpcController(NpcConfig config) : cfg_(std::move(config)), spec_(cfg_.horizon) {
  // Validate everything a step relies on.
  validate_horizon(spec_);
  validate_prediction_settings("npc", cfg_.model, spec_.period, cfg_.soft_penalty);
  if (cfg_.max_iterations < 1) throw std::invalid_argument("npc: max_iterations must be >= 1");
  if (!std::isfinite(cfg_.max_time) || cfg_.max_time < 0.0) {
    throw std::invalid_argument("npc: max_time must be finite and >= 0");
  }
  if (!std::isfinite(cfg_.tolerance) || cfg_.tolerance < 0.0) {
    throw std::invalid_argument("npc: tolerance must be finite and >= 0");
  }

  // Sizes, bounds and the outputs a plan can move (y(k+1) cannot when CB = 0).
  const int Np = spec_.horizon;
  num_moves_ = spec_.num_moves();
  num_deflection_rows_ = 4 * spec_.control_horizon;
  CB_ = cfg_.model.C * cfg_.model.B;
  free_outputs_.clear();
  for (int o = 0; o < 2 * Np; ++o) {
    if (o < 2 && CB_.row(o).isZero(0.0)) continue;
    free_outputs_.push_back(o);
  }
  y_ref_.setZero(2 * Np);
  y_min_.resize(2 * Np);
  y_max_.resize(2 * Np);
  stack_output_bounds(spec_, y_min_, y_max_);
  cached_dU_.setZero(num_moves_);
  plan_.setZero(num_moves_);

  // The two SLSQP programs: rate bounds as variable bounds, the rest as rows.
  const int K = static_cast<int>(free_outputs_.size());
  slack_of_.resize(K);
  programs_ = std::make_unique<Programs>(Programs{nlopt::opt(nlopt::LD_SLSQP, num_moves_),
                                                  nlopt::opt(nlopt::LD_SLSQP, num_moves_ + K)});
  configure_program(programs_->hard, false);
  configure_program(programs_->soft, true);
  reset();
}

void NpcController::configure_program(nlopt::opt& o, bool soft) {
  const int hard_rows = num_deflection_rows_ + 2 * static_cast<int>(free_outputs_.size());
  const double du = spec_.move_limit();
  const double inf = std::numeric_limits<double>::infinity();
  const unsigned n = o.get_dimension();
  std::vector<double> lower(n, 0.0), upper(n, inf);
  for (int j = 0; j < num_moves_; ++j) {
    lower[j] = -du;
    upper[j] = du;
  }
  o.set_lower_bounds(lower);
  o.set_upper_bounds(upper);
  o.set_min_objective(soft ? NpcCallbacks::soft_cost : NpcCallbacks::hard_cost, this);
  o.add_inequality_mconstraint(NpcCallbacks::rows, this,
                               std::vector<double>(hard_rows, cfg_.tolerance));
  o.set_maxeval(cfg_.max_iterations);
  o.set_maxtime(cfg_.max_time);
  o.set_ftol_rel(cfg_.tolerance);
}

NpcController::~NpcController() = default;

void NpcController::reset() {
  plan_.setZero();
  plan_valid_ = false;
  cache_valid_ = false;
  soft_used_ = false;
  failure_.clear();
}

void NpcController::evaluate(const double* dU) {
  const Eigen::Map<const Eigen::VectorXd> d(dU, num_moves_);
  if (cache_valid_ && d == cached_dU_) return;
  cached_dU_ = d;
  predict_nonlinear(cfg_.model, spec_, x_, u_prev_, cached_dU_, &pred_);
  cache_valid_ = true;
}

double NpcController::cost(const Eigen::Ref<const Eigen::VectorXd>& dU, Eigen::VectorXd* grad) {
  if (dU.size() != num_moves_) throw std::invalid_argument("npc: cost of a plan of wrong size");
  const Eigen::VectorXd d = dU;
  evaluate(d.data());
  if (grad != nullptr) grad->resize(num_moves_);
  return NpcCallbacks::cost_with_gradient(this, num_moves_, grad ? grad->data() : nullptr);
}

Eigen::VectorXd NpcController::constraints(const Eigen::Ref<const Eigen::VectorXd>& dU,
                                           Eigen::MatrixXd* jac) {
  if (dU.size() != num_moves_) throw std::invalid_argument("npc: rows of a plan of wrong size");
  const Eigen::VectorXd d = dU;
  const int m = num_deflection_rows_ + 2 * static_cast<int>(free_outputs_.size());
  Eigen::VectorXd c(m);
  using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  RowMajor g(m, num_moves_);
  NpcCallbacks::rows(m, c.data(), num_moves_, d.data(), jac ? g.data() : nullptr, this);
  if (jac != nullptr) *jac = g;
  return c;
}

bool NpcController::solve_program(nlopt::opt& o, std::vector<double>* x, int* evaluations,
                                  bool* capped) {
  double f = 0.0;
  bool ok = false;
  try {
    const nlopt::result r = o.optimize(*x, f);
    *capped = r == nlopt::MAXEVAL_REACHED || r == nlopt::MAXTIME_REACHED;
    ok = true;
  } catch (const nlopt::roundoff_limited&) {
    failure_ = "roundoff-limited";
  } catch (const nlopt::forced_stop&) {
    failure_ = "forced stop";
  } catch (const std::bad_alloc&) {
    failure_ = "out of memory";
  } catch (const std::invalid_argument& e) {
    failure_ = std::string("invalid argument: ") + e.what();
  } catch (const std::runtime_error& e) {
    failure_ = std::string("failure: ") + e.what();
  }
  *evaluations += o.get_numevals();
  return ok;
}

void NpcController::plan_violations(const Eigen::Ref<const Eigen::VectorXd>& dU,
                                    double* input_violation, double* output_violation) {
  // Rate bounds on every move, deflection bounds on every planned input.
  const Vector2 limit = spec_.actuator.deflection_limit();
  const double du = spec_.move_limit();
  double vin = 0.0;
  Vector2 u = u_prev_;
  for (int i = 0; i < spec_.control_horizon; ++i) {
    const Vector2 d = dU.segment<2>(2 * i);
    u += d;
    for (int e = 0; e < 2; ++e) {
      vin = std::max(vin, std::abs(d[e]) - du);
      vin = std::max(vin, std::abs(u[e]) - limit[e]);
    }
  }
  // Output bounds over the whole prediction (the fixed first step included).
  const Eigen::VectorXd d = dU;
  evaluate(d.data());
  double vout = 0.0;
  for (Eigen::Index o = 0; o < pred_.Y.size(); ++o) {
    vout = std::max({vout, pred_.Y[o] - y_max_[o], y_min_[o] - pred_.Y[o]});
  }
  *input_violation = vin;
  *output_violation = vout;
}

ControlOutput NpcController::fallback(const Vector2& u_prev, const std::string& why) {
  failure_ = why;
  ControlOutput out;
  out.status = SolveStatus::kFallback;
  soft_used_ = false;
  cache_valid_ = false;
  if (!u_prev.allFinite()) {
    out.u.setZero();
    plan_valid_ = false;
    return out;
  }
  // The previous plan's next move (zero once the plan is used up), and the
  // plan shifted so that a further fallback continues along it.
  Vector2 move = Vector2::Zero();
  if (plan_valid_) {
    if (spec_.control_horizon >= 2) move = plan_.segment<2>(2);
    const int nm = num_moves_;
    for (int j = 0; j + 2 < nm; ++j) plan_[j] = plan_[j + 2];
    plan_.tail<2>().setZero();
  }
  out.u = safe_input(spec_, u_prev, u_prev + move);
  return out;
}

ControlOutput NpcController::step(const ControlInput& in) {
  if (in.reference == nullptr) throw std::invalid_argument("npc: step without a reference");
  failure_.clear();
  soft_used_ = false;
  if (!in.x_hat.allFinite() || !in.u_prev.allFinite()) {
    return fallback(in.u_prev, "non-finite estimate or input");
  }
  // The step's data: estimate, input, reference preview.
  x_ = in.x_hat;
  u_prev_ = in.u_prev;
  cache_valid_ = false;
  stack_reference(spec_, *in.reference, in.t, y_ref_);
  if (!y_ref_.allFinite()) return fallback(in.u_prev, "non-finite reference");

  // Hard bounds that no plan can meet: a rate-limited move toward the limits.
  if (!input_bounds_feasible(spec_, u_prev_)) {
    ControlOutput out;
    out.status = SolveStatus::kInfeasible;
    out.u = safe_input(spec_, u_prev_, u_prev_);
    const Vector2 limit = spec_.actuator.deflection_limit();
    out.max_violation = std::max(0.0, (u_prev_.cwiseAbs() - limit).maxCoeff() - spec_.move_limit());
    plan_valid_ = false;
    return out;
  }

  // Warm start: the previous plan shifted by one move, inside the rate bounds.
  const int nm = num_moves_;
  const double du = spec_.move_limit();
  std::vector<double> x(nm, 0.0);
  if (plan_valid_) {
    for (int j = 0; j + 2 < nm; ++j) x[j] = std::clamp(plan_[j + 2], -du, du);
  }
  const double tol = std::max(cfg_.tolerance, kMinFeasibilityTolerance);

  // 1. Hard output rows.
  int evaluations = 0;
  bool capped = false;
  double vin = 0.0, vout = 0.0;
  bool accepted = false;
  if (solve_program(programs_->hard, &x, &evaluations, &capped)) {
    const Eigen::Map<const Eigen::VectorXd> dU(x.data(), nm);
    plan_violations(dU, &vin, &vout);
    // Violations of the fixed first step are no reason to relax the rest.
    double vfree = 0.0;
    for (int o : free_outputs_) {
      vfree = std::max({vfree, pred_.Y[o] - y_max_[o], y_min_[o] - pred_.Y[o]});
    }
    accepted = vin <= tol && vfree <= tol;
  }

  // 2. Soft output rows, from the hard program's iterate (inside the rate
  //    bounds) with the slacks that make it feasible: first slacks only on
  //    the rows near or past their bounds (header: Screening), then, if a
  //    row kept hard is active at that solution, on every row.
  if (!accepted && !cfg_.force_failure) {
    soft_used_ = true;
    const int K = static_cast<int>(free_outputs_.size());
    std::vector<double> start(nm, 0.0);
    for (int j = 0; j < nm; ++j) start[j] = std::isfinite(x[j]) ? std::clamp(x[j], -du, du) : 0.0;
    evaluate(start.data());
    const Eigen::VectorXd y_start = pred_.Y;
    // Distance of row s from its nearer bound at the start (< 0: broken).
    auto margin_at = [&](const Eigen::VectorXd& Y, int s) {
      const int o = free_outputs_[s];
      return std::min(y_max_[o] - Y[o], Y[o] - y_min_[o]);
    };
    auto screen = [&](int o) { return 0.25 * (y_max_[o] - y_min_[o]); };
    int slacks = 0;
    for (int s = 0; s < K; ++s) {
      const int o = free_outputs_[s];
      const double w = screen(o);
      slack_of_[s] = (!std::isfinite(w) || margin_at(y_start, s) < w) ? slacks++ : -1;
    }
    bool solved = false;
    for (int pass = 0; pass < 2 && !solved; ++pass) {
      if (pass == 1) {  // every row gets its slack
        for (int s = 0; s < K; ++s) slack_of_[s] = s;
        slacks = K;
      }
      std::vector<double> xs(nm + slacks, 0.0);
      std::copy(start.begin(), start.end(), xs.begin());
      for (int s = 0; s < K; ++s) {
        if (slack_of_[s] >= 0) xs[nm + slack_of_[s]] = std::max(0.0, -margin_at(y_start, s));
      }
      nlopt::opt reduced;
      if (slacks < K) {
        reduced = nlopt::opt(nlopt::LD_SLSQP, nm + slacks);
        configure_program(reduced, true);
      }
      nlopt::opt& o = slacks < K ? reduced : programs_->soft;
      failure_.clear();
      capped = false;
      if (!solve_program(o, &xs, &evaluations, &capped)) continue;
      x.assign(xs.begin(), xs.begin() + nm);
      const Eigen::Map<const Eigen::VectorXd> dU(x.data(), nm);
      plan_violations(dU, &vin, &vout);
      bool hard_row_active = false;
      for (int s = 0; s < K && slacks < K; ++s) {
        hard_row_active |= slack_of_[s] < 0 && margin_at(pred_.Y, s) <= tol;
      }
      solved = !hard_row_active;
    }
    accepted = solved && vin <= tol;
    if (solved && !accepted) failure_ = "deflection or rate bound broken";
  }
  if (!accepted) {
    ControlOutput out = fallback(in.u_prev, failure_.empty() ? "no acceptable plan" : failure_);
    out.iterations = evaluations;
    return out;
  }

  // 3. Status, plan, and the first move inside the deflection and rate limits.
  ControlOutput out;
  out.iterations = evaluations;
  if (vout > tol) {
    out.status = SolveStatus::kSoft;
    out.max_violation = vout;
  } else {
    out.status = capped ? SolveStatus::kApproximate : SolveStatus::kOptimal;
    out.max_violation = std::max(vin, vout);
  }
  plan_ = Eigen::Map<const Eigen::VectorXd>(x.data(), nm);
  plan_valid_ = true;
  out.u = safe_input(spec_, u_prev_, u_prev_ + plan_.head<2>());
  return out;
}

}  // namespace auvdive
