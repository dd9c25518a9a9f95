#include "controllers/dive_model/dive_model.h"

#include <cmath>

namespace auvdive {

const char* linearization_name(Linearization lin) {
  switch (lin) {
    case Linearization::kPaper:
      return "paper";
    case Linearization::kTaylor:
      return "taylor";
    case Linearization::kQuasiLpv:
      return "quasi-lpv";
  }
  return "?";
}

Vector4 DiveModel::g(const Vector4& x) const {
  const double w = x[kHeaveVel], q = x[kPitchRate];
  Vector4 out = Vector4::Zero();
  for (int i = 0; i < 2; ++i) {
    out[i] = g_coef(i, 0) * w * std::abs(w) + g_coef(i, 1) * q * std::abs(q) + g_coef(i, 2) * w * q;
  }
  return out;
}

Matrix4 DiveModel::g_jacobian(const Vector4& x) const {
  // d(x|x|)/dx = 2|x|, so the entries are those of the paper's Sec. 2.2.
  const double w = x[kHeaveVel], q = x[kPitchRate];
  Matrix4 J = Matrix4::Zero();
  for (int i = 0; i < 2; ++i) {
    J(i, 0) = 2.0 * g_coef(i, 0) * std::abs(w) + g_coef(i, 2) * q;
    J(i, 1) = 2.0 * g_coef(i, 1) * std::abs(q) + g_coef(i, 2) * w;
  }
  return J;
}

Matrix4 DiveModel::g_factor(const Vector4& x) const {
  // g_i = (g_i1 |w| + g_i3 q) w + (g_i2 |q|) q: the cross term goes with w.
  const double w = x[kHeaveVel], q = x[kPitchRate];
  Matrix4 G = Matrix4::Zero();
  for (int i = 0; i < 2; ++i) {
    G(i, 0) = g_coef(i, 0) * std::abs(w) + g_coef(i, 2) * q;
    G(i, 1) = g_coef(i, 1) * std::abs(q);
  }
  return G;
}

Vector4 DiveModel::step(const Vector4& x, const Vector2& u, const Vector2& w) const {
  return A * x + g(x) + B * u + D * w;
}

AffineStep DiveModel::linearize(const Vector4& x_lin, Linearization lin) const {
  AffineStep s;
  switch (lin) {
    case Linearization::kPaper:
      s.A = A + g_jacobian(x_lin);
      s.c.setZero();
      break;
    case Linearization::kTaylor: {
      const Matrix4 J = g_jacobian(x_lin);
      s.A = A + J;
      s.c = g(x_lin) - J * x_lin;
      break;
    }
    case Linearization::kQuasiLpv:
      s.A = A + g_factor(x_lin);
      s.c.setZero();
      break;
  }
  return s;
}

DiveModel DiveModel::without_nonlinearity() const {
  DiveModel m = *this;
  m.g_coef.setZero();
  return m;
}

}  // namespace auvdive
