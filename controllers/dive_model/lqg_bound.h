// The H2-optimal (LQG) reference for depth keeping: discrete Riccati and
// Lyapunov solvers, a rational shaping filter for a wave-load spectrum, and
// the closed-loop output variance of the LQG controller of a linear plant.
//
// The plant, sampled at the control period Ts:
//
//   x(k+1) = A x(k) + B u(k) + G n(k),   E n n' = W   (process noise)
//   y(k)   = C x(k) + v(k),              E v v' = V   (measurement noise)
//
// The controller minimizes E[(Cz x)^2] + rho E[u'u] with the current
// estimate: u(k) = -K xf(k), xf(k) = xp(k) + L (y(k) - C xp(k)) (the
// measurement of sample k is used at sample k, as the closed loop does),
// xp(k+1) = A xf(k) + B u(k). K comes from the control Riccati equation,
// L = P C' (C P C' + V)^-1 from the filter Riccati equation of P (the
// one-step prediction covariance). The variance of Cz x is read from the
// stationary covariance of the closed loop of plant and estimator, which
// solves a discrete Lyapunov equation. No input or rate limits: as rho goes
// to 0 the output variance falls to the least any causal controller of this
// linear plant with these measurements can reach.
#pragma once

#include <Eigen/Dense>
#include <vector>

namespace auvdive {

struct RiccatiSolution {
  Eigen::MatrixXd X;
  int iterations = 0;
  double residual = 0;  // max |entry| of the equation's residual, relative to max |X|
};

// The stabilizing solution of X = A'XA - A'XB (R + B'XB)^-1 B'XA + Q
// (Q >= 0, R > 0) by the structure-preserving doubling algorithm. Stops
// when successive iterates differ by less than tol relative to X; throws
// std::runtime_error if that does not happen in max_iterations or the
// residual of the solution exceeds 1e-6 (no stabilizing solution).
RiccatiSolution solve_dare(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                           const Eigen::MatrixXd& Q, const Eigen::MatrixXd& R, double tol = 1e-13,
                           int max_iterations = 200);

// The solution of S = A S A' + Q for a Schur-stable A, by doubling
// (S = sum A^k Q A'^k). Throws std::runtime_error if A is not stable
// (the sum does not converge).
Eigen::MatrixXd solve_discrete_lyapunov(const Eigen::MatrixXd& A, const Eigen::MatrixXd& Q,
                                        double tol = 1e-14, int max_iterations = 100);

struct LqgProblem {
  Eigen::MatrixXd A, B, G, W, C, V;
  Eigen::RowVectorXd Cz;  // the output whose variance is minimized
  double rho = 1e-6;      // input weight
};

struct LqgSolution {
  Eigen::MatrixXd K;           // u = -K xf
  Eigen::MatrixXd L;           // xf = xp + L (y - C xp)
  Eigen::MatrixXd X;           // control Riccati solution
  Eigen::MatrixXd P;           // filter Riccati solution (prediction covariance)
  Eigen::MatrixXd covariance;  // stationary covariance of [x; xp]
  double output_variance = 0;  // E (Cz x)^2
  double input_variance = 0;   // E u'u
  double spectral_radius = 0;  // of the closed loop
  int control_iterations = 0, filter_iterations = 0;
};

// Solves both Riccati equations and the closed-loop Lyapunov equation.
// Throws std::runtime_error (from the solvers) or std::invalid_argument
// for inconsistent sizes.
LqgSolution solve_lqg(const LqgProblem& p);

// ---- the rate- and deflection-limited bound ----------------------------------
//
// The plant of an LqgProblem (its rho unused) with the input as a state:
// u(k) = u(k-1) + du(k), the new input du. For multipliers mu_i >= 0
// (deflection) and lambda_i > 0 (rate) the LQG of the augmented plant
// [x; u(k-1)] with the cost
//   E (Cz x)^2 + sum_i mu_i E u_i^2 + sum_i lambda_i E du_i^2
// minimizes that cost over all causal controllers with these measurements
// (which know their own past inputs). Its estimator is the current
// estimator of the original plant (u(k-1) is known exactly, not estimated):
// xf = xp + L (y - C xp), du = -Kx xf - Ku u(k-1), xp(k+1) = A xf + B u.
struct RateLqgSolution {
  Eigen::MatrixXd K;  // du = -K [xf; u(k-1)]
  Eigen::MatrixXd L;
  Eigen::MatrixXd covariance;      // stationary covariance of [x; xp; u(k-1)]
  double output_variance = 0;      // E (Cz x)^2
  Eigen::VectorXd input_variance;  // E u_i^2
  Eigen::VectorXd step_variance;   // E du_i^2
  double spectral_radius = 0;      // of the closed loop
};
RateLqgSolution solve_rate_lqg(const LqgProblem& plant, const Eigen::VectorXd& mu,
                               const Eigen::VectorXd& lambda);

// Variance caps per input: E u_i^2 <= input_cap_i, E du_i^2 <= step_cap_i
// (a controller with |u_i| <= limit_i and |du_i| <= rate_limit Ts meets
// them with limit_i^2 and (rate_limit Ts)^2). An input cap of +inf is no
// constraint.
struct VarianceCaps {
  Eigen::VectorXd input_cap;
  Eigen::VectorXd step_cap;
};

struct ConstrainedLqgSolution {
  // The dual value g(mu, lambda) = E z^2 + sum mu_i (E u_i^2 - input_cap_i)
  // + sum lambda_i (E du_i^2 - step_cap_i) at the final multipliers: for
  // ANY multipliers >= 0 it is at most E z^2 of every causal controller that
  // meets the caps (weak duality: such a controller's E z^2 is at least its
  // Lagrangian, which is at least the Lagrangian's minimum, the LQG's), so
  // it is a lower bound whether or not the search converged; at the dual
  // optimum it equals E z^2 of the constrained optimum.
  double bound_variance = 0;
  RateLqgSolution lqg;  // at the final multipliers
  Eigen::VectorXd mu, lambda;
  // max over the constraints of |value / cap - 1| for a multiplier above
  // kMultiplierFloor, max(0, value / cap - 1) for one at it (the residual
  // of the KKT conditions)
  double kkt_residual = 0;
  bool converged = false;
  int sweeps = 0;  // coordinate sweeps over the multipliers
  int solves = 0;  // solve_rate_lqg calls
};

// The least multiplier of a finite cap: the dual search keeps every
// multiplier at or above it (a zero deflection weight would leave the
// trim of pitch and fins that holds depth unpenalized, no stabilizing
// Riccati solution); a slack constraint's term in the dual value is then
// -kMultiplierFloor times its slack, so the bound is lower by at most
// that (1e-9 m^2/rad^2 x 0.27 rad^2 for a 30 deg fin).
inline constexpr double kMultiplierFloor = 1e-9;

// Maximizes the dual g over the multipliers by coordinate ascent: g is
// concave and its derivative in a multiplier is that constraint's
// value - cap, non-increasing in the multiplier, so each step sets one
// multiplier where its constraint holds with equality (bracketing by
// decades and the Illinois method on log multiplier against log
// value / cap), or at kMultiplierFloor when its constraint is slack there.
// Starts at rate multipliers 1 and deflection multipliers at the floor (0
// for an infinite cap, which stays 0). Sweeps until kkt_residual <= tol
// (converged) or max_sweeps. Throws std::invalid_argument for caps of the
// wrong size or not > 0, and std::runtime_error from the solvers.
ConstrainedLqgSolution solve_rate_limited_lqg(const LqgProblem& plant, const VarianceCaps& caps,
                                              double tol = 1e-6, int max_sweeps = 200);

// A second-order shaping filter H(s) = gain s / (s^2 + 2 zeta omega0 s +
// omega0^2) driven by white noise of unit two-sided intensity: its output
// has the one-sided spectrum |H(i w)|^2 / pi and variance
// gain^2 / (4 zeta omega0) (the linear wave model of Fossen's handbook).
struct ShapingFilter {
  double omega0 = 1;
  double zeta = 0.1;
  double gain = 0;
  double density(double omega) const;  // one-sided [unit^2 s/rad]
  double variance() const;
};

// The shaping filter fitted to a one-sided spectrum sampled at omega
// (equally spaced, increasing): omega0 at the largest density, the gain
// so that the variance is the spectrum's (sum of density * d_omega), zeta
// by golden-section search in [0.01, 2] minimizing the squared difference
// of the log densities over the bins above 1e-3 of the peak. Throws
// std::invalid_argument for an empty or all-zero spectrum.
ShapingFilter fit_shaping_filter(const std::vector<double>& omega,
                                 const std::vector<double>& density);

// The filter sampled at Ts exactly: the state [xi, d xi/dt] of
// xi'' + 2 zeta omega0 xi' + omega0^2 xi = n, output gain * xi', as
// x(k+1) = Phi x(k) + n_k with E n_k n_k' = Qd (Van Loan's method).
struct SampledFilter {
  Eigen::Matrix2d Phi;
  Eigen::Matrix2d Qd;
  Eigen::RowVector2d C;
};
SampledFilter sample_filter(const ShapingFilter& f, double Ts);

}  // namespace auvdive
