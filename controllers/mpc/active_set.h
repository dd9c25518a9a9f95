// The exact backend: Goldfarb and Idnani's dual active-set method
// ("A numerically stable dual method for solving strictly convex quadratic
// programs", Math. Programming 27, 1983). It starts at the unconstrained
// minimum -E^-1 F, adds the most violated constraint at a time and drops
// constraints whose multiplier would turn negative, keeping the factors
// J = L^-T Q and R of the active normals up to date with Givens rotations.
// Every iterate is dual feasible; the first primal feasible one is optimal.
// It detects infeasibility exactly (a violated hard constraint that depends
// linearly on active ones with no multiplier left to give).
//
// Soft rows (exact L1 penalty rho, see qp.h) are the same method with the
// dual box 0 <= lambda_i <= rho: a soft row whose multiplier reaches rho
// leaves the active set as `saturated` (violated, charged rho per unit, its
// rho M_i' folded into the gradient), and a saturated row that becomes
// over-satisfied re-enters from the other side (M_i x >= gamma_i, with
// lambda_i = rho - u falling toward 0). This is Goldfarb-Idnani applied to
// the problem with one slack per soft row in the limit of a vanishing
// quadratic slack weight, without ever forming the slacks. A soft row can
// always give way, so only hard rows make a problem infeasible.
#pragma once

#include <vector>

#include "controllers/mpc/qp.h"

namespace auvdive {

class ActiveSetSolver final : public QpSolver {
 public:
  explicit ActiveSetSolver(const ActiveSetSettings& settings = {});
  const char* name() const override { return "active-set"; }
  // iterations counts the additions and removals of active constraints.
  void solve(const QpProblem& problem, QpResult* result) override;

 private:
  // Grows the workspace to n variables and m constraints (never shrinks).
  void reserve(int n, int m);
  // Adds row p with orientation sign (+1: M_p x <= gamma_p, -1: M_p x >=
  // gamma_p; its normal transformed by J is d_) to the active set.
  void add_constraint(int n, int p, int sign, double multiplier);
  // Removes the active constraint at position l of the active set (the
  // caller sets the row's new state).
  void drop_constraint(int n, int l);
  // Sets a row's state and its orientation in the violation scan.
  void set_state(int row, char state);

  ActiveSetSettings settings_;
  int n_ = 0;          // variables the n-sized workspace is sized for
  int q_ = 0;          // active constraints
  Eigen::MatrixXd L_;  // Cholesky factor of E
  Eigen::MatrixXd J_;  // L^-T times the accumulated rotations
  Eigen::MatrixXd R_;  // upper triangular factor of the active normals
  Eigen::VectorXd x_, d_, z_, r_, u_;
  Eigen::VectorXd violation_;    // M x - gamma, per row (capacity-sized)
  Eigen::VectorXd orientation_;  // +1 inactive, -1 saturated, 0 in the active set
  Eigen::VectorXd threshold_;    // violation tolerance per row
  std::vector<int> active_;      // row index of each active constraint
  std::vector<int> sign_;        // its orientation (+1 upper bound, -1 held saturated row)
  std::vector<char> state_;      // per row: inactive, active, saturated, held
};

}  // namespace auvdive
