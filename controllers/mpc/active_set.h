// The exact backend: Goldfarb and Idnani's dual active-set method
// ("A numerically stable dual method for solving strictly convex quadratic
// programs", Math. Programming 27, 1983). It starts at the unconstrained
// minimum -E^-1 F, adds the most violated constraint at a time and drops
// constraints whose multiplier would turn negative, keeping the factors
// J = L^-T Q and R of the active normals up to date with Givens rotations.
// Every iterate is dual feasible; the first primal feasible one is optimal.
// It detects infeasibility exactly (a violated constraint that depends
// linearly on active ones with no multiplier left to give).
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
  // Adds constraint p (its normal transformed by J is d_) to the active set.
  void add_constraint(int n, int p, double multiplier);
  // Removes the active constraint at position l of the active set.
  void drop_constraint(int n, int l);

  ActiveSetSettings settings_;
  int n_ = 0;          // variables the n-sized workspace is sized for
  int q_ = 0;          // active constraints
  Eigen::MatrixXd L_;  // Cholesky factor of E
  Eigen::MatrixXd J_;  // L^-T times the accumulated rotations
  Eigen::MatrixXd R_;  // upper triangular factor of the active normals
  Eigen::VectorXd x_, d_, z_, r_, u_;
  Eigen::VectorXd violation_;  // M x - gamma, per row (capacity-sized)
  std::vector<int> active_;    // row index of each active constraint
  std::vector<char> is_active_;
};

}  // namespace auvdive
