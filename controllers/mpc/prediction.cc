#include "controllers/mpc/prediction.h"

#include <stdexcept>
#include <string>

namespace auvdive {

void CondensedPrediction::resize(int Np, int Nu) {
  if (Np < 1 || Nu < 1 || Nu > Np) {
    throw std::invalid_argument(
        "prediction: need horizon >= 1 and 1 <= control_horizon <= horizon"
        " (got horizon " +
        std::to_string(Np) + ", control_horizon " + std::to_string(Nu) + ")");
  }
  horizon = Np;
  control_horizon = Nu;
  Psi.resize(2 * Np, 4);
  Gamma.resize(2 * Np, 2);
  Theta.resize(2 * Np, 2 * Nu);
  offset.resize(2 * Np);
}

void condense_prediction(const AffineStep& step, const Matrix42& B, const Matrix24& C,
                         CondensedPrediction* out) {
  const int Np = out->horizon, Nu = out->control_horizon;
  // Walk the powers once: C Ab^t and the running sum P_{t+1} = sum_{s<=t} C Ab^s.
  Matrix24 power = C;  // C Ab^t, starting at t = 0
  Matrix24 partial = Matrix24::Zero();
  for (int i = 0; i < Np; ++i) {
    partial += power;                                          // P_{i+1}
    out->Gamma.block<2, 2>(2 * i, 0).noalias() = partial * B;  // S_{i+1}
    out->offset.segment<2>(2 * i).noalias() = partial * step.c;
    power = power * step.A;  // C Ab^{i+1}
    out->Psi.block<2, 4>(2 * i, 0) = power;
  }
  // Theta's blocks are shifted copies of Gamma's, block (i, j) = S_{i-j+1}:
  // column 2j + e is Gamma's column e moved down by 2j rows.
  const int rows = 2 * Np;
  for (int j = 0; j < Nu; ++j) {
    for (int e = 0; e < 2; ++e) {
      auto column = out->Theta.col(2 * j + e);
      column.head(2 * j).setZero();
      column.tail(rows - 2 * j) = out->Gamma.col(e).head(rows - 2 * j);
    }
  }
}

void free_response(const CondensedPrediction& pred, const Vector4& x, const Vector2& u_prev,
                   Eigen::Ref<Eigen::VectorXd> y) {
  for (int i = 0; i < pred.horizon; ++i) {
    y.segment<2>(2 * i).noalias() = pred.Psi.block<2, 4>(2 * i, 0) * x;
    y.segment<2>(2 * i).noalias() += pred.Gamma.block<2, 2>(2 * i, 0) * u_prev;
    y.segment<2>(2 * i) += pred.offset.segment<2>(2 * i);
  }
}

}  // namespace auvdive
