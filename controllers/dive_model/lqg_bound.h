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
