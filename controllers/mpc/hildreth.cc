#include "controllers/mpc/hildreth.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>

namespace auvdive {
namespace {

// The polish: rounds of active-set changes per attempt, the KKT tolerance
// (relative to 1 + |gamma_i| for rows, to 1 + max |lambda| for the
// multipliers' signs), and how far a row must stick out of the span of the
// rows chosen before it (relative to its norm) to be added.
constexpr int kPolishRounds = 16;
constexpr double kPolishTolerance = 1e-9;
constexpr double kIndependence = 1e-8;
// A row's place in the polish.
enum PolishState : char { kInactive = 0, kActive = 1, kSaturated = 2 };

}  // namespace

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
    x0t_.resize(n);
    xu_.resize(n);
    xp_.resize(n);
    basis_.resize(n, n);
    R_.resize(n, n);
    rhs_.resize(n);
    chosen_.reserve(n);
  }
  if (m > norm2_.size()) {
    norm2_.resize(m);
    lambda_.resize(m);
    cap_.resize(m);
    working_.reserve(m);
    lambda_p_.resize(m);
    state_.resize(m);
    next_state_.resize(m);
    priority_.resize(m);
    order_.reserve(m);
  }
}

bool HildrethSolver::polish(const QpProblem& p) {
  const int n = n_;
  const int m = static_cast<int>(p.M.rows());
  // Row i's slack at x~ and the tolerance of its bound (the active-set
  // backend's and the controller's: relative to 1 + |gamma_i|).
  auto slack = [&](int i, const Eigen::VectorXd& xt) {
    return p.gamma[i] - dot_n(&W_(0, i), xt.data(), n);
  };
  auto tolerance = [&](int i) { return kPolishTolerance * (1.0 + std::abs(p.gamma[i])); };

  // The sets guessed from the sweeps' iterate: a hard row is active if it
  // carries a multiplier or is violated; a soft row is saturated (lambda =
  // rho) if violated, active if it carries a multiplier and holds.
  for (int i = 0; i < m; ++i) {
    lambda_p_[i] = lambda_[i];
    priority_[i] = 0;
    if (norm2_[i] == 0.0) {
      state_[i] = kInactive;
      continue;
    }
    const double s = slack(i, xt_);
    if (!is_soft_row(p, i)) {
      state_[i] = (lambda_[i] > 0.0 || s < -tolerance(i)) ? kActive : kInactive;
    } else if (s < -tolerance(i)) {
      state_[i] = kSaturated;
    } else {
      state_[i] = (lambda_[i] > 0.0 && s <= tolerance(i)) ? kActive : kInactive;
    }
  }

  for (int round = 0; round < kPolishRounds; ++round) {
    // x~ with the saturated rows' multipliers in: x~0 - sum_U rho w_i.
    xu_ = x0t_;
    order_.clear();
    for (int i = 0; i < m; ++i) {
      if (state_[i] == kSaturated) xu_ -= cap_[i] * W_.col(i);
      if (state_[i] == kActive) order_.push_back(i);
    }
    // Equality rows: first those left out before while violated (most often
    // first), then hard before soft, larger multipliers first, then the row
    // order; at most n linearly independent ones (Gram-Schmidt, W_B = Q R).
    std::sort(order_.begin(), order_.end(), [&](int a, int b) {
      if (priority_[a] != priority_[b]) return priority_[a] > priority_[b];
      const bool soft_a = is_soft_row(p, a), soft_b = is_soft_row(p, b);
      if (soft_a != soft_b) return !soft_a;
      if (lambda_p_[a] != lambda_p_[b]) return lambda_p_[a] > lambda_p_[b];
      return a < b;
    });
    chosen_.clear();
    for (int i : order_) {
      const int r = static_cast<int>(chosen_.size());
      if (r == n) break;
      auto q = basis_.col(r);
      q = W_.col(i);
      for (int k = 0; k < r; ++k) {
        R_(k, r) = basis_.col(k).dot(q);
        q -= R_(k, r) * basis_.col(k);
      }
      const double residual = q.norm();
      if (!(residual > kIndependence * std::sqrt(norm2_[i]))) continue;
      R_(r, r) = residual;
      q /= residual;
      chosen_.push_back(i);
    }
    // mu from R'R mu = W_B' xu - gamma_B, and x~ = xu - W_B mu.
    const int b = static_cast<int>(chosen_.size());
    for (int k = 0; k < b; ++k) {
      rhs_[k] = dot_n(&W_(0, chosen_[k]), xu_.data(), n) - p.gamma[chosen_[k]];
    }
    for (int k = 0; k < b; ++k) {  // R' z = rhs
      double s = rhs_[k];
      for (int j = 0; j < k; ++j) s -= R_(j, k) * rhs_[j];
      rhs_[k] = s / R_(k, k);
    }
    for (int k = b - 1; k >= 0; --k) {  // R mu = z
      double s = rhs_[k];
      for (int j = k + 1; j < b; ++j) s -= R_(k, j) * rhs_[j];
      rhs_[k] = s / R_(k, k);
    }
    xp_ = xu_;
    for (int i = 0; i < m; ++i) lambda_p_[i] = state_[i] == kSaturated ? cap_[i] : 0.0;
    for (int k = 0; k < b; ++k) {
      xp_ -= rhs_[k] * W_.col(chosen_[k]);
      lambda_p_[chosen_[k]] = rhs_[k];
    }
    if (!xp_.allFinite()) return false;

    // The KKT conditions, row by row; a row that fails moves (all at once,
    // as in a primal-dual active-set step).
    const double multiplier_scale = 1.0 + lambda_p_.head(m).cwiseAbs().maxCoeff();
    bool optimal = true;
    for (int i = 0; i < m; ++i) {
      next_state_[i] = state_[i];
      if (norm2_[i] == 0.0) continue;
      const bool in_basis =
          state_[i] == kActive && std::find(chosen_.begin(), chosen_.end(), i) != chosen_.end();
      const double s = slack(i, xp_);
      if (in_basis) {
        if (lambda_p_[i] < -kPolishTolerance * multiplier_scale) {
          optimal = false;
          next_state_[i] = kInactive;
        } else if (lambda_p_[i] > cap_[i]) {
          optimal = false;
          next_state_[i] = kSaturated;
        }
      } else if (state_[i] == kSaturated) {
        if (s > tolerance(i)) {
          optimal = false;
          next_state_[i] = kActive;
        }
      } else if (s < -tolerance(i)) {
        // Violated: a row becomes active, or saturated if it is a soft row
        // the basis left out (it cannot hold with equality next to them).
        optimal = false;
        next_state_[i] = is_soft_row(p, i) && state_[i] == kActive ? kSaturated : kActive;
        if (state_[i] == kActive) ++priority_[i];  // a candidate the basis left out
      } else {
        next_state_[i] = kInactive;
      }
    }
    if (optimal) {
      for (int i = 0; i < m; ++i) lambda_[i] = std::clamp(lambda_p_[i], 0.0, cap_[i]);
      xt_ = xp_;
      return true;
    }
    std::swap(state_, next_state_);
  }
  return false;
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
  x0t_ = xt_;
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
    // The polish, at sweeps 1, 2, 4, 8, ... and at the cap.
    const bool polish_now =
        (iterations & (iterations - 1)) == 0 || iterations == settings_.max_iterations;
    if (settings_.polish && polish_now && !contradiction && polish(p)) {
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
