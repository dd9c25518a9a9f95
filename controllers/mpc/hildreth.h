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
//
// Why the sweeps alone stall on PC-NMOL's QPs: there n = 2 Nu = 4 and the
// solution is typically a vertex of 4 deflection or rate rows with up to
// 30 soft output rows saturated at rho = 1e4 (or, after a warm start, soft
// multipliers at rho that must return to 0). Every soft row's normal lies
// in the span of the 4 hard ones, so the dual (rank 4 in ~130 dimensions)
// is linear along the ridge that trades soft against hard multipliers at
// a fixed x, and a sweep moves along it only by about violation / H_ii:
// thousands of sweeps for a ridge of length rho, whatever the scaling of
// the rows (the iterates are invariant under it) or the tolerance (at the
// cap the plans were still 0.1-0.6 rad from the optimum).
//
// The polish (HildrethSettings::polish) finishes from the sweeps' active
// set: at sweeps 1, 2, 4, 8, ... and at the cap it guesses the hard rows
// that hold with equality (multiplier > 0 or violated), the soft rows at
// rho (violated) and the soft rows with equality, solves the equality
// problem on at most n linearly independent rows (x~ = x~0 - sum lambda_i
// w_i, exact), and accepts it only if every KKT condition holds: hard rows
// and inactive soft rows within 1e-9 (1 + |gamma_i|), multipliers in
// [0, rho_i] (signs within 1e-9 of their scale), saturated soft rows
// violated, equality soft rows with a multiplier inside the box. A failed
// check moves the failing rows between the sets and tries again (up to 16
// rounds, a primal-dual active-set step; a violated hard row that the
// basis left out goes first next time, a violated soft one is saturated);
// a polish that fails leaves the
// sweeps' iterate untouched. An accepted polish is the exact optimum, so a
// QP the sweeps would have converged on keeps its solution to within the
// sweeps' tolerance.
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
  // The polish from the current iterate (lambda_, xt_): on success lambda_
  // and xt_ hold the verified optimum and it returns true; otherwise they
  // are left as they were.
  bool polish(const QpProblem& problem);

  HildrethSettings settings_;
  int n_ = 0;
  Eigen::MatrixXd L_;       // Cholesky factor of E
  Eigen::MatrixXd W_;       // n x capacity: column i is w_i = L^-1 M_i'
  Eigen::VectorXd norm2_;   // |w_i|^2 = H_ii
  Eigen::VectorXd lambda_;  // dual iterate
  Eigen::VectorXd cap_;     // upper end of each multiplier's box (rho or inf)
  Eigen::VectorXd xt_;      // x~ = L' x
  std::vector<int> working_;
  // The polish's workspace.
  Eigen::VectorXd x0t_;                   // -L^-1 F (x~ at lambda = 0)
  Eigen::VectorXd xu_, xp_;               // x~ with the saturated rows in; the polished x~
  Eigen::MatrixXd basis_;                 // orthonormal basis of the chosen rows' w_i
  Eigen::MatrixXd R_;                     // W_B = basis_ R_ (upper triangular)
  Eigen::VectorXd rhs_;                   // right-hand side, then the chosen rows' multipliers
  Eigen::VectorXd lambda_p_;              // multipliers of the polished point
  std::vector<char> state_, next_state_;  // per row: inactive, active, saturated
  std::vector<int> order_, chosen_;       // candidate equality rows; the chosen ones
  std::vector<int> priority_;             // times a row was left out of the basis while violated
};

}  // namespace auvdive
