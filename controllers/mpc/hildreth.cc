#include "controllers/mpc/hildreth.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace auvdive {

HildrethSolver::HildrethSolver(const HildrethSettings& settings) : settings_(settings) {
  if (settings_.max_iterations < 1) {
    throw std::invalid_argument("hildreth: max_iterations must be at least 1");
  }
  if (!(settings_.tolerance > 0.0)) {
    throw std::invalid_argument("hildreth: tolerance must be positive");
  }
  if (!(settings_.relaxation > 0.0 && settings_.relaxation < 2.0)) {
    throw std::invalid_argument("hildreth: relaxation must be in (0, 2)");
  }
}

void HildrethSolver::reserve(int n, int m) {
  if (n != n_ || m > W_.cols()) {
    n_ = n;
    L_.resize(n, n);
    xt_.resize(n);
    W_.resize(n, std::max<Eigen::Index>(m, W_.cols()));
  }
  if (m > norm2_.size()) {
    norm2_.resize(m);
    lambda_.resize(m);
    cap_.resize(m);
    working_.reserve(m);
  }
}

void HildrethSolver::solve(const QpProblem& p, QpResult* res) {
  check_qp_shape(p);
  if (!p.gamma.allFinite()) throw std::invalid_argument("hildreth: gamma is not finite");
  const int n = static_cast<int>(p.E.rows());
  const int m = static_cast<int>(p.M.rows());
  reserve(n, m);

  // Factor E = L L'.
  L_ = p.E;
  if (!cholesky_in_place(L_)) {
    throw std::invalid_argument("hildreth: E is not positive definite (or not finite)");
  }
  // Forward substitution with L, in place on a column.
  auto forward = [&](Eigen::Ref<Eigen::VectorXd> v) {
    for (int j = 0; j < n; ++j) {
      double s = v[j];
      for (int k = 0; k < j; ++k) s -= L_(j, k) * v[k];
      v[j] = s / L_(j, j);
    }
  };

  // The transformed rows w_i = L^-1 M_i' and their squared norms H_ii.
  double largest_norm2 = 0.0;
  for (int i = 0; i < m; ++i) {
    W_.col(i) = p.M.row(i).transpose();
    forward(W_.col(i));
    norm2_[i] = W_.col(i).squaredNorm();
    if (!std::isfinite(norm2_[i])) throw std::invalid_argument("hildreth: M is not finite");
    largest_norm2 = std::max(largest_norm2, norm2_[i]);
  }
  // The box of each multiplier: [0, rho] for soft rows, [0, inf) for hard.
  const double rho = p.soft_penalty;
  for (int i = 0; i < m; ++i) {
    cap_[i] = is_soft_row(p, i) ? rho : std::numeric_limits<double>::infinity();
  }
  // Rows with no (numerical) dependence on x are skipped; if their bound
  // fails, no x satisfies a hard one, and a soft one is charged rho.
  const double zero_row = 1e-24 * std::max(largest_norm2, 1e-300);
  bool contradiction = false;
  for (int i = 0; i < m; ++i) {
    if (norm2_[i] <= zero_row) {
      norm2_[i] = 0.0;
      const bool fails = p.gamma[i] < -1e-12 * (1.0 + std::abs(p.gamma[i]));
      if (fails && !is_soft_row(p, i)) contradiction = true;
    }
  }

  // Start at the unconstrained minimum x~ = -L^-1 F with lambda = 0, or
  // at the given multipliers (clipped to lambda >= 0) and their x~.
  xt_ = -p.F;
  forward(xt_);
  if (!xt_.allFinite()) throw std::invalid_argument("hildreth: F is not finite");
  lambda_.head(m).setZero();
  if (p.dual_start != nullptr && p.dual_start->size() >= m && p.dual_start->head(m).allFinite()) {
    for (int i = 0; i < m; ++i) {
      const double start = std::min((*p.dual_start)[i], cap_[i]);
      if (start > 0.0 && norm2_[i] > 0.0) {
        lambda_[i] = start;
        xt_ -= start * W_.col(i);
      }
    }
  }

  // Sweeps: full ones, then over the working set until it settles.
  const double omega = settings_.relaxation;
  bool converged = false;
  bool full_sweep = true;
  int iterations = 0;
  while (iterations < settings_.max_iterations) {
    ++iterations;
    double largest_move = 0.0;
    const int count = full_sweep ? m : static_cast<int>(working_.size());
    for (int c = 0; c < count; ++c) {
      const int i = full_sweep ? c : working_[c];
      if (norm2_[i] == 0.0) continue;
      const double* w = &W_(0, i);
      const double slack = p.gamma[i] - dot_n(w, xt_.data(), n);
      const double updated = std::clamp(lambda_[i] - omega * slack / norm2_[i], 0.0, cap_[i]);
      const double change = updated - lambda_[i];
      if (change != 0.0) {
        double* xt = xt_.data();
        for (int k = 0; k < n; ++k) xt[k] -= change * w[k];
        lambda_[i] = updated;
        largest_move = std::max(largest_move, std::abs(change) * std::sqrt(norm2_[i]));
      }
    }
    const bool settled = largest_move <= settings_.tolerance * std::max(1.0, xt_.norm());
    if (settled && full_sweep) {
      converged = true;
      break;
    }
    if (full_sweep) {
      // Continue on the rows that carry a multiplier.
      working_.clear();
      for (int i = 0; i < m; ++i) {
        if (lambda_[i] > 0.0) working_.push_back(i);
      }
      full_sweep = false;
    } else if (settled) {
      full_sweep = true;
    }
  }

  // Back to x = L^-T x~.
  res->x.resize(n);
  for (int j = n - 1; j >= 0; --j) {
    double s = xt_[j];
    for (int k = j + 1; k < n; ++k) s -= L_(k, j) * res->x[k];
    res->x[j] = s / L_(j, j);
  }
  // Soft zero rows whose bound fails carry rho (they do not move x).
  for (int i = 0; i < m; ++i) {
    if (norm2_[i] == 0.0 && is_soft_row(p, i) && p.gamma[i] < 0.0) lambda_[i] = rho;
  }
  res->multipliers = lambda_.head(m);
  res->iterations = iterations;
  res->max_violation = max_constraint_violation(p, res->x, &res->soft_violation);
  if (contradiction) {
    res->status = QpStatus::kInfeasible;
  } else {
    res->status = converged ? QpStatus::kOptimal : QpStatus::kApproximate;
  }
}

}  // namespace auvdive
