// The vertical-plane diving model the controllers predict with:
//
//   x(k+1) = A x(k) + g(x(k)) + B u(k) + D w(k),   y(k) = C x(k)
//
// x = [w, q, z, theta] (SNAME: heave velocity and depth positive down,
// pitch positive nose-up), u = [bow, stern] elevator angles in radians,
// w = [Z_wave, M_wave]. g has the form of the paper's Eq. 15 in rows 1 and
// 2: g_i1 x1|x1| + g_i2 x2|x2| + g_i3 x1 x2; rows 3 and 4 are zero.
//
// B is stored in the input order [bow, stern]. The paper's printed B has
// its columns in the order [stern, bow] (column 1 acts aft of the centre of
// gravity, column 2 forward of it); src/plant/paper_model.cc is the one
// place that reorders them.
#pragma once

#include <Eigen/Dense>

namespace auvdive {

using Vector2 = Eigen::Vector2d;
using Vector4 = Eigen::Vector4d;
using Matrix2 = Eigen::Matrix2d;
using Matrix4 = Eigen::Matrix4d;
using Matrix42 = Eigen::Matrix<double, 4, 2>;
using Matrix24 = Eigen::Matrix<double, 2, 4>;

// Indices into the state and input vectors.
enum StateIndex : int { kHeaveVel = 0, kPitchRate = 1, kDepth = 2, kPitch = 3 };
enum InputIndex : int { kBow = 0, kStern = 1 };

// How the controller's prediction model is linearized about an estimate.
enum class Linearization {
  kPaper,     // A + dg/dx(x_hat) as the transition matrix, no offset (paper Eq. 13-14)
  kTaylor,    // A + dg/dx(x_hat), plus the offset g(x_hat) - dg/dx(x_hat) x_hat
  kQuasiLpv,  // A + G(x_hat) with g(x) = G(x) x exactly, no offset
};

// The name scenario files use ("paper", "taylor", "quasi-lpv").
const char* linearization_name(Linearization lin);

// An affine one-step model x(k+1) = A x(k) + B u(k) + c about some point.
struct AffineStep {
  Matrix4 A;
  Vector4 c;
};

struct DiveModel {
  Matrix4 A = Matrix4::Identity();
  Matrix42 B = Matrix42::Zero();  // columns [bow, stern]
  Matrix24 C = Matrix24::Zero();
  Matrix42 D = Matrix42::Zero();
  Eigen::Matrix<double, 2, 3> g_coef = Eigen::Matrix<double, 2, 3>::Zero();
  double Ts = 0.1;

  // The nonlinear term g(x).
  Vector4 g(const Vector4& x) const;
  // Its exact Jacobian dg/dx at x.
  Matrix4 g_jacobian(const Vector4& x) const;
  // The quasi-LPV factor G(x) with G(x) x = g(x) exactly.
  Matrix4 g_factor(const Vector4& x) const;
  // One step of the full nonlinear model.
  Vector4 step(const Vector4& x, const Vector2& u, const Vector2& w = Vector2::Zero()) const;
  // Measured outputs [depth, pitch].
  Vector2 output(const Vector4& x) const { return C * x; }
  // The affine one-step model used for prediction about x_lin.
  AffineStep linearize(const Vector4& x_lin, Linearization lin) const;
  // The same model with g switched off (used to compare NPC and PC-NMOL on
  // one problem).
  DiveModel without_nonlinearity() const;
};

}  // namespace auvdive
