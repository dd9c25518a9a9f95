// The paper's backend: Hildreth's procedure, coordinate-wise minimization
// of the dual (paper Eq. 22-25, after Wang 2009, Sec. 2.4)
//
//   minimize 1/2 lambda' H lambda + lambda' K  over lambda >= 0,
//   H = M E^-1 M',  K = gamma + M E^-1 F,  x = -E^-1 (F + M' lambda).
//
// H is never formed. With E = L L' and w_i = L^-1 M_i', H_ij = w_i' w_j,
// and the transformed primal x~ = L' x = -L^-1 F - sum_i lambda_i w_i makes
// the dual gradient of coordinate i the constraint slack gamma_i - w_i' x~.
// One coordinate update therefore costs O(n) (update x~ by the change of
// lambda_i times w_i) instead of O(m), and a sweep O(m n) instead of O(m^2).
//
// It starts from lambda = 0 (the unconstrained minimum), or from
// QpProblem::dual_start when given (a warm start from the previous sample).
//
// Soft rows (exact L1 penalty rho, see qp.h) only change the coordinate
// update: lambda_i is clipped to [0, rho] instead of [0, inf).
//
// Sweeps alternate between all rows and the working set (rows with
// lambda_i > 0), so inactive rows are only checked once the active ones
// have settled. Convergence: a full sweep in which no coordinate moves x~
// by more than tolerance * max(1, |x~|). At the cap the result is
// `approximate` with its true largest violation; rows with M_i = 0 are
// skipped (and make the problem `infeasible` when hard with gamma_i < 0).
#pragma once

#include <vector>

#include "controllers/mpc/qp.h"

namespace auvdive {

class HildrethSolver final : public QpSolver {
 public:
  explicit HildrethSolver(const HildrethSettings& settings = {});
  const char* name() const override { return "hildreth"; }
  // iterations counts sweeps, over all rows or over the working set.
  void solve(const QpProblem& problem, QpResult* result) override;

 private:
  // Grows the workspace to n variables and m constraints (never shrinks).
  void reserve(int n, int m);

  HildrethSettings settings_;
  int n_ = 0;
  Eigen::MatrixXd L_;       // Cholesky factor of E
  Eigen::MatrixXd W_;       // n x capacity: column i is w_i = L^-1 M_i'
  Eigen::VectorXd norm2_;   // |w_i|^2 = H_ii
  Eigen::VectorXd lambda_;  // dual iterate
  Eigen::VectorXd cap_;     // upper end of each multiplier's box (rho or inf)
  Eigen::VectorXd xt_;      // x~ = L' x
  std::vector<int> working_;
};

}  // namespace auvdive
