#include "controllers/mpc/qp.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "controllers/mpc/active_set.h"
#include "controllers/mpc/hildreth.h"

namespace auvdive {

const char* qp_status_name(QpStatus s) {
  switch (s) {
    case QpStatus::kOptimal:
      return "optimal";
    case QpStatus::kApproximate:
      return "approximate";
    case QpStatus::kInfeasible:
      return "infeasible";
  }
  return "?";
}

const char* qp_backend_name(QpBackend backend) {
  switch (backend) {
    case QpBackend::kActiveSet:
      return "active-set";
    case QpBackend::kHildreth:
      return "hildreth";
  }
  return "?";
}

std::unique_ptr<QpSolver> make_qp_solver(QpBackend backend, const HildrethSettings& hildreth,
                                         const ActiveSetSettings& active_set) {
  switch (backend) {
    case QpBackend::kActiveSet:
      return std::make_unique<ActiveSetSolver>(active_set);
    case QpBackend::kHildreth:
      return std::make_unique<HildrethSolver>(hildreth);
  }
  throw std::invalid_argument("make_qp_solver: unknown backend");
}

KktResiduals kkt_residuals(const QpProblem& p, const QpResult& r) {
  KktResiduals k;
  const Eigen::Index n = p.E.rows(), m = p.M.rows();
  if (r.x.size() != n || r.multipliers.size() != m) {
    throw std::invalid_argument("kkt_residuals: result sizes do not match the problem");
  }
  // Stationarity: E x + F + M' lambda = 0.
  const Eigen::VectorXd grad = p.E * r.x + p.F + p.M.transpose() * r.multipliers;
  k.stationarity = n > 0 ? grad.cwiseAbs().maxCoeff() : 0.0;
  // Feasibility and complementarity, row by row.
  for (Eigen::Index i = 0; i < m; ++i) {
    const double slack = p.gamma[i] - p.M.row(i).dot(r.x);
    const double lambda = r.multipliers[i];
    k.dual = std::max(k.dual, -lambda);
    if (is_soft_row(p, static_cast<int>(i))) {
      k.dual = std::max(k.dual, lambda - p.soft_penalty);
      k.complementarity = std::max(k.complementarity, lambda * std::max(0.0, slack));
      k.complementarity =
          std::max(k.complementarity, (p.soft_penalty - lambda) * std::max(0.0, -slack));
    } else {
      k.primal = std::max(k.primal, -slack);
      k.complementarity = std::max(k.complementarity, std::abs(lambda * slack));
    }
  }
  return k;
}

bool cholesky_in_place(Eigen::Ref<Eigen::MatrixXd> A) {
  const Eigen::Index n = A.rows();
  // Column by column (the classic left-looking form); n is small here.
  for (Eigen::Index j = 0; j < n; ++j) {
    double d = A(j, j);
    for (Eigen::Index k = 0; k < j; ++k) d -= A(j, k) * A(j, k);
    if (!(d > 0.0) || !std::isfinite(d)) return false;
    const double ljj = std::sqrt(d);
    A(j, j) = ljj;
    for (Eigen::Index i = j + 1; i < n; ++i) {
      double s = A(i, j);
      for (Eigen::Index k = 0; k < j; ++k) s -= A(i, k) * A(j, k);
      A(i, j) = s / ljj;
    }
  }
  return true;
}

double max_constraint_violation(const QpProblem& p, const Eigen::Ref<const Eigen::VectorXd>& x,
                                double* soft_violation) {
  double hard = 0.0, soft = 0.0;
  for (Eigen::Index i = 0; i < p.M.rows(); ++i) {
    const double v = row_dot(p.M, i, x.data()) - p.gamma[i];
    if (is_soft_row(p, static_cast<int>(i))) {
      soft = std::max(soft, v);
    } else {
      hard = std::max(hard, v);
    }
  }
  if (soft_violation != nullptr) *soft_violation = soft;
  return hard;
}

void check_qp_shape(const QpProblem& p) {
  const Eigen::Index n = p.E.rows();
  if (p.E.cols() != n || p.F.size() != n || p.M.cols() != n || p.gamma.size() != p.M.rows()) {
    throw std::invalid_argument("QP: inconsistent sizes (E " + std::to_string(p.E.rows()) + "x" +
                                std::to_string(p.E.cols()) + ", F " + std::to_string(p.F.size()) +
                                ", M " + std::to_string(p.M.rows()) + "x" +
                                std::to_string(p.M.cols()) + ", gamma " +
                                std::to_string(p.gamma.size()) + ")");
  }
  if (n == 0) throw std::invalid_argument("QP: no variables");
  if (p.soft_begin < 0 || p.soft_end > p.M.rows() || p.soft_begin > p.soft_end) {
    throw std::invalid_argument("QP: soft rows [" + std::to_string(p.soft_begin) + ", " +
                                std::to_string(p.soft_end) + ") outside the " +
                                std::to_string(p.M.rows()) + " rows");
  }
  if (p.soft_end > p.soft_begin && !(p.soft_penalty > 0.0 && std::isfinite(p.soft_penalty))) {
    throw std::invalid_argument("QP: soft rows need a finite positive soft_penalty");
  }
}

void check_qp_problem(const QpProblem& p) {
  check_qp_shape(p);
  if (!p.E.allFinite() || !p.F.allFinite() || !p.M.allFinite() || !p.gamma.allFinite()) {
    throw std::invalid_argument("QP: the problem data are not finite");
  }
}

}  // namespace auvdive
