#include "controllers/mpc/active_set.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace auvdive {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Where a row stands. kHeld: a saturated soft row in the active set from
// the other side (lambda = rho - u).
enum RowState : char { kInactive = 0, kActive = 1, kSaturated = 2, kHeld = 3 };

// A rotation (c, s) with [c s; -s c] [a; b] = [h; 0]; returns h.
double givens(double a, double b, double* c, double* s) {
  const double h = std::hypot(a, b);
  if (h == 0.0) {
    *c = 1.0;
    *s = 0.0;
  } else {
    *c = a / h;
    *s = b / h;
  }
  return h;
}

}  // namespace

ActiveSetSolver::ActiveSetSolver(const ActiveSetSettings& settings) : settings_(settings) {
  if (settings_.max_iterations < 1) {
    throw std::invalid_argument("active-set: max_iterations must be at least 1");
  }
  if (!(settings_.feasibility_tolerance > 0.0)) {
    throw std::invalid_argument("active-set: feasibility_tolerance must be positive");
  }
}

void ActiveSetSolver::reserve(int n, int m) {
  if (n != n_) {
    n_ = n;
    L_.resize(n, n);
    J_.resize(n, n);
    R_.resize(n, n);
    x_.resize(n);
    d_.resize(n);
    z_.resize(n);
    r_.resize(n);
    u_.resize(n);
    active_.resize(n);
    sign_.resize(n);
  }
  if (m > violation_.size()) {
    violation_.resize(m);
    orientation_.resize(m);
    threshold_.resize(m);
    state_.resize(m);
  }
}

void ActiveSetSolver::set_state(int row, char state) {
  state_[row] = state;
  orientation_[row] = state == kInactive ? 1.0 : (state == kSaturated ? -1.0 : 0.0);
}

void ActiveSetSolver::add_constraint(int n, int p, int sign, double multiplier) {
  // Rotate d_ so that its entries below q_ vanish; J_ takes the same
  // rotations on its columns, and d_[0..q_] becomes column q_ of R_.
  for (int i = n - 1; i > q_; --i) {
    double c, s;
    d_[i - 1] = givens(d_[i - 1], d_[i], &c, &s);
    d_[i] = 0.0;
    for (int k = 0; k < n; ++k) {
      const double a = J_(k, i - 1), b = J_(k, i);
      J_(k, i - 1) = c * a + s * b;
      J_(k, i) = -s * a + c * b;
    }
  }
  for (int k = 0; k <= q_; ++k) R_(k, q_) = d_[k];
  active_[q_] = p;
  sign_[q_] = sign;
  u_[q_] = multiplier;
  set_state(p, sign > 0 ? kActive : kHeld);
  ++q_;
}

void ActiveSetSolver::drop_constraint(int n, int l) {
  // Shift the later columns of R_ left; R_ becomes upper Hessenberg from l.
  for (int j = l; j < q_ - 1; ++j) {
    active_[j] = active_[j + 1];
    sign_[j] = sign_[j + 1];
    u_[j] = u_[j + 1];
    for (int k = 0; k <= j + 1; ++k) R_(k, j) = R_(k, j + 1);
  }
  // Restore the triangle with rotations of rows (j, j+1), mirrored on J_.
  for (int j = l; j < q_ - 1; ++j) {
    double c, s;
    R_(j, j) = givens(R_(j, j), R_(j + 1, j), &c, &s);
    R_(j + 1, j) = 0.0;
    for (int k = j + 1; k < q_ - 1; ++k) {
      const double a = R_(j, k), b = R_(j + 1, k);
      R_(j, k) = c * a + s * b;
      R_(j + 1, k) = -s * a + c * b;
    }
    for (int k = 0; k < n; ++k) {
      const double a = J_(k, j), b = J_(k, j + 1);
      J_(k, j) = c * a + s * b;
      J_(k, j + 1) = -s * a + c * b;
    }
  }
  --q_;
}

void ActiveSetSolver::solve(const QpProblem& p, QpResult* res) {
  check_qp_shape(p);
  const int n = static_cast<int>(p.E.rows());
  const int m = static_cast<int>(p.M.rows());
  reserve(n, m);

  // Factor E = L L' and form J = L^-T (upper triangular) by back-substitution.
  L_ = p.E;
  if (!cholesky_in_place(L_)) {
    throw std::invalid_argument("active-set: E is not positive definite (or not finite)");
  }
  J_.setZero();
  for (int c = 0; c < n; ++c) {
    J_(c, c) = 1.0 / L_(c, c);
    for (int i = c - 1; i >= 0; --i) {
      double s = 0.0;
      for (int k = i + 1; k <= c; ++k) s += L_(k, i) * J_(k, c);
      J_(i, c) = -s / L_(i, i);
    }
  }

  // The unconstrained minimum x = -J J' F.
  d_.noalias() = J_.transpose() * p.F;
  x_.noalias() = J_ * d_;
  x_ = -x_;
  if (!x_.allFinite()) throw std::invalid_argument("active-set: F is not finite");
  q_ = 0;
  std::fill(state_.begin(), state_.begin() + m, kInactive);
  orientation_.head(m).setOnes();
  const double rho = p.soft_penalty;
  // A row counts as violated beyond tol (1 + |gamma_i|).
  const double tol = settings_.feasibility_tolerance;
  threshold_.head(m) = tol * (1.0 + p.gamma.array().abs());
  QpStatus status = QpStatus::kOptimal;
  int iterations = 0;
  bool done = false;
  bool first_scan = true;
  bool violations_current = false;  // violation_ belongs to the final x_
  while (!done) {
    // Step 1: the most violated row: an inactive row above its bound, or a
    // saturated soft row below it (charged rho for a violation it no longer
    // has). orientation_ is +1, -1 or 0 (active) per row, so the choice is
    // one vectorized pass: the largest orientation * (M x - gamma) - tol.
    int worst = -1, sign = 1;
    double worst_violation = 0.0;
    if (m > 0) {
      constraint_residual(p.M, x_.data(), p.gamma, violation_.head(m));
      if (first_scan && !violation_.head(m).allFinite()) {
        throw std::invalid_argument("active-set: M or gamma is not finite");
      }
      first_scan = false;
      Eigen::Index i;
      const double score =
          (orientation_.head(m).array() * violation_.head(m).array() - threshold_.head(m).array())
              .maxCoeff(&i);
      if (score > 0.0) {
        worst = static_cast<int>(i);
        sign = orientation_[worst] > 0.0 ? 1 : -1;
        worst_violation = sign * violation_[worst];
      }
    }
    if (worst < 0) {  // primal feasible (soft rows: consistent): optimal
      violations_current = true;
      break;
    }

    // Step 2: move toward row `worst` (normal n = -sign M_worst' in the form
    // n'x >= -sign gamma) until it holds, an active multiplier reaches a
    // bound of its box, or (soft rows) its own multiplier reaches rho.
    const bool worst_soft = is_soft_row(p, worst);
    double u_plus = 0.0;
    double violation = worst_violation;
    while (true) {
      if (++iterations > settings_.max_iterations) {
        status = QpStatus::kApproximate;
        done = true;
        break;
      }
      d_.noalias() = J_.transpose() * p.M.row(worst).transpose();
      if (sign > 0) d_ = -d_;
      // Primal direction z = J2 d2 and dual direction r = R^-1 d1.
      const int free_dims = n - q_;
      z_.noalias() = J_.rightCols(free_dims) * d_.tail(free_dims);
      const double zz = d_.tail(free_dims).squaredNorm();
      for (int j = q_ - 1; j >= 0; --j) {
        double s = d_[j];
        for (int k = j + 1; k < q_; ++k) s -= R_(j, k) * r_[k];
        r_[j] = s / R_(j, j);
      }
      // Partial step: the largest step that keeps every active multiplier
      // in its box (>= 0, and <= rho for soft rows).
      double t1 = kInf;
      int blocking = -1;
      bool to_cap = false;
      for (int j = 0; j < q_; ++j) {
        double t;
        if (r_[j] > 0.0) {
          t = u_[j] / r_[j];
        } else if (r_[j] < 0.0 && is_soft_row(p, active_[j])) {
          t = (rho - u_[j]) / -r_[j];
        } else {
          continue;
        }
        if (t < t1) {
          t1 = t;
          blocking = j;
          to_cap = r_[j] < 0.0;
        }
      }
      // Full step: the step that makes row `worst` hold with equality. A
      // null direction (zz ~ 0) means the normal lies in the active span.
      const bool null_direction = !(zz > 1e-20 * d_.squaredNorm());
      const double t2 = null_direction ? kInf : violation / zz;
      // Cap step: a soft row gives way once its multiplier reaches rho.
      const double t3 = worst_soft ? rho - u_plus : kInf;

      const double t = std::min(t1, std::min(t2, t3));
      if (t == kInf) {
        status = QpStatus::kInfeasible;
        done = true;
        break;
      }
      if (!null_direction) x_ += t * z_;
      for (int j = 0; j < q_; ++j) u_[j] -= t * r_[j];
      u_plus += t;
      if (t2 <= t1 && t2 <= t3) {
        add_constraint(n, worst, sign, u_plus);
        break;
      }
      if (t3 <= t1) {
        // Row `worst` saturates (or, seen from below, stops being charged).
        set_state(worst, sign > 0 ? kSaturated : kInactive);
        break;
      }
      // An active row leaves: at zero multiplier it is inactive (or back to
      // saturated), at rho it saturates (or is no longer charged).
      const int leaving = active_[blocking];
      const bool upper_side = sign_[blocking] > 0;
      set_state(leaving, (to_cap == upper_side) ? kSaturated : kInactive);
      drop_constraint(n, blocking);
      const double v = row_dot(p.M, worst, x_.data()) - p.gamma[worst];
      violation = sign > 0 ? v : -v;
    }
  }

  // Copy out x, the multipliers and the violations.
  res->status = status;
  res->iterations = iterations;
  res->x = x_;
  res->multipliers.setZero(m);
  for (int i = 0; i < m; ++i) {
    if (state_[i] == kSaturated) res->multipliers[i] = rho;
  }
  for (int j = 0; j < q_; ++j) {
    const double lambda = sign_[j] > 0 ? u_[j] : rho - u_[j];
    const double cap = is_soft_row(p, active_[j]) ? rho : kInf;
    res->multipliers[active_[j]] = std::clamp(lambda, 0.0, cap);
  }
  if (violations_current) {
    // The last scan was at the final x: read the violations off it.
    double hard = 0.0, soft = 0.0;
    for (int i = 0; i < m; ++i) {
      double& worst = is_soft_row(p, i) ? soft : hard;
      worst = std::max(worst, violation_[i]);
    }
    res->max_violation = hard;
    res->soft_violation = soft;
  } else {
    res->max_violation = max_constraint_violation(p, x_, &res->soft_violation);
  }
}

}  // namespace auvdive
