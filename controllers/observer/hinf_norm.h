// Figures of a linear discrete-time error system
//
//   e(k+1) = A e(k) + B w(k),   output C e(k)
//
// its spectral radius and its H-infinity norm (the peak over frequency of
// the largest singular value of C (e^{j theta} I - A)^{-1} B).
#pragma once

#include <Eigen/Dense>

namespace auvdive {

// max |eigenvalue of A| (A square).
double spectral_radius(const Eigen::MatrixXd& A);

// The largest singular value of C (e^{j theta} I - A)^{-1} B at one
// normalized frequency theta [rad/sample].
double frequency_gain(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& C,
                      double theta);

struct HinfNorm {
  double norm = 0.0;       // +inf when A is not Schur stable
  double frequency = 0.0;  // theta of the peak [rad/sample], in [0, pi]
};

// The H-infinity norm by a sweep over [0, pi] (a uniform grid plus the
// angles of A's eigenvalues, so that a sharp resonance is not stepped
// over), each local maximum then refined by golden-section search to
// 1e-10 rad. Throws std::invalid_argument on mismatched sizes.
HinfNorm discrete_hinf_norm(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                            const Eigen::MatrixXd& C);
// The same with the whole state as output (C = I).
HinfNorm discrete_hinf_norm(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B);

}  // namespace auvdive
