// The condensed (batch) prediction of the paper's Eq. 16 for an affine
// one-step model x(k+1) = Ab x(k) + B u(k) + c, y = C x, with the input
// written as increments u(k+i) = u(k+i-1) + du(k+i), moves only for
// i < Nu (held afterwards) and the future disturbance taken as zero:
//
//   Y = Psi x(k) + Gamma u(k-1) + offset + Theta dU
//
//   Y      = [y(k+1); ...; y(k+Np)]                (2 Np, [depth, pitch] per step)
//   dU     = [du(k); ...; du(k+Nu-1)]              (2 Nu, [bow, stern] per move)
//   Psi    = [C Ab; C Ab^2; ...; C Ab^Np]
//   Gamma  = [S_1; S_2; ...; S_Np],  S_l = sum_{t<l} C Ab^t B
//   Theta  = block (i, j) = S_{i-j+1} for i >= j (1-based), else 0
//   offset = [P_1 c; ...; P_Np c],   P_l = sum_{t<l} C Ab^t
//
// The offset is zero for the paper's and the quasi-LPV linearization and
// carries the Taylor remainder g(x0) - dg/dx(x0) x0 otherwise.
#pragma once

#include "controllers/dive_model/dive_model.h"

namespace auvdive {

struct CondensedPrediction {
  int horizon = 0;          // Np
  int control_horizon = 0;  // Nu
  Eigen::MatrixXd Psi;      // 2 Np x 4
  Eigen::MatrixXd Gamma;    // 2 Np x 2
  Eigen::MatrixXd Theta;    // 2 Np x 2 Nu
  Eigen::VectorXd offset;   // 2 Np

  // Sizes the matrices for Np >= 1 and 1 <= Nu <= Np (throws
  // std::invalid_argument otherwise); allocates only when sizes change.
  void resize(int horizon, int control_horizon);
};

// Fills `out` (already resized) from the one-step model `step` (Ab, c) and
// the model's B and C. O(Np) small products, no allocation.
void condense_prediction(const AffineStep& step, const Matrix42& B, const Matrix24& C,
                         CondensedPrediction* out);

// The free response Psi x + Gamma u_prev + offset (the outputs if no move
// is made), written into `y` (size 2 Np).
void free_response(const CondensedPrediction& pred, const Vector4& x, const Vector2& u_prev,
                   Eigen::Ref<Eigen::VectorXd> y);

}  // namespace auvdive
