#include "controllers/mpc/active_set.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace auvdive {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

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
  }
  if (m > violation_.size()) {
    violation_.resize(m);
    is_active_.resize(m);
  }
}

void ActiveSetSolver::add_constraint(int n, int p, double multiplier) {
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
  u_[q_] = multiplier;
  is_active_[p] = 1;
  ++q_;
}

void ActiveSetSolver::drop_constraint(int n, int l) {
  is_active_[active_[l]] = 0;
  // Shift the later columns of R_ left; R_ becomes upper Hessenberg from l.
  for (int j = l; j < q_ - 1; ++j) {
    active_[j] = active_[j + 1];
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
  check_qp_problem(p);
  const int n = static_cast<int>(p.E.rows());
  const int m = static_cast<int>(p.M.rows());
  reserve(n, m);

  // Factor E = L L' and form J = L^-T (upper triangular) by back-substitution.
  L_ = p.E;
  if (!cholesky_in_place(L_)) {
    throw std::invalid_argument("active-set: E is not positive definite");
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
  q_ = 0;
  std::fill(is_active_.begin(), is_active_.begin() + m, 0);

  const double tol = settings_.feasibility_tolerance;
  QpStatus status = QpStatus::kOptimal;
  int iterations = 0;
  bool done = false;
  while (!done) {
    // Step 1: the most violated inactive constraint.
    int worst = -1;
    double worst_violation = 0.0;
    if (m > 0) {
      violation_.head(m).noalias() = p.M * x_;
      violation_.head(m) -= p.gamma;
    }
    for (int i = 0; i < m; ++i) {
      const double v = violation_[i];
      if (is_active_[i]) continue;
      if (v > tol * (1.0 + std::abs(p.gamma[i])) && v > worst_violation) {
        worst = i;
        worst_violation = v;
      }
    }
    if (worst < 0) break;  // primal feasible: optimal

    // Step 2: move toward constraint `worst` (normal n = -M_worst' in the
    // form n'x >= -gamma) until it holds or an active multiplier hits zero.
    double u_plus = 0.0;
    double violation = worst_violation;
    while (true) {
      if (++iterations > settings_.max_iterations) {
        status = QpStatus::kApproximate;
        done = true;
        break;
      }
      d_.noalias() = J_.transpose() * p.M.row(worst).transpose();
      d_ = -d_;
      // Primal direction z = J2 d2 and dual direction r = R^-1 d1.
      const int free_dims = n - q_;
      z_.noalias() = J_.rightCols(free_dims) * d_.tail(free_dims);
      const double zz = d_.tail(free_dims).squaredNorm();
      for (int j = q_ - 1; j >= 0; --j) {
        double s = d_[j];
        for (int k = j + 1; k < q_; ++k) s -= R_(j, k) * r_[k];
        r_[j] = s / R_(j, j);
      }
      // Partial step: the largest step that keeps every active multiplier >= 0.
      double t1 = kInf;
      int drop = -1;
      for (int j = 0; j < q_; ++j) {
        if (r_[j] > 0.0 && u_[j] / r_[j] < t1) {
          t1 = u_[j] / r_[j];
          drop = j;
        }
      }
      // Full step: the step that makes constraint `worst` hold with equality.
      // A null direction (zz ~ 0) means the normal lies in the active span.
      const bool null_direction = !(zz > 1e-20 * d_.squaredNorm());
      const double t2 = null_direction ? kInf : violation / zz;

      if (t1 == kInf && t2 == kInf) {
        status = QpStatus::kInfeasible;
        done = true;
        break;
      }
      if (t2 == kInf) {
        // Dual step only, then drop the blocking constraint.
        for (int j = 0; j < q_; ++j) u_[j] -= t1 * r_[j];
        u_plus += t1;
        drop_constraint(n, drop);
        continue;
      }
      const double t = std::min(t1, t2);
      x_ += t * z_;
      for (int j = 0; j < q_; ++j) u_[j] -= t * r_[j];
      u_plus += t;
      if (t2 <= t1) {
        add_constraint(n, worst, u_plus);
        break;
      }
      drop_constraint(n, drop);
      violation = dot_n(p.M.row(worst).data(), x_.data(), n) - p.gamma[worst];
    }
  }

  // Copy out x, the multipliers of the active rows and the violation.
  res->status = status;
  res->iterations = iterations;
  res->x = x_;
  res->multipliers.setZero(m);
  for (int j = 0; j < q_; ++j) res->multipliers[active_[j]] = std::max(0.0, u_[j]);
  res->max_violation = max_constraint_violation(p, x_);
}

}  // namespace auvdive
