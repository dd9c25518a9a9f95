// The full-order nonlinear observer FOSO (Sundarapandian 2002 form), the
// paper's baseline:
//
//   x_hat(k+1) = A x_hat(k) + g(x_hat(k)) + B u(k) + L (y(k) - C x_hat(k))
//
// with L from the full-order analogue of LMI (5) (controllers/observer/lmi.h),
// so that it is compared with ROSO under the same Lipschitz and H-infinity
// treatment. Its estimate at k is the prediction made at k-1; y(k) enters
// the next one.
#pragma once

#include <optional>

#include "controllers/interfaces.h"
#include "controllers/observer/lmi.h"

namespace auvdive {

struct FosoConfig {
  DiveModel model;
  LmiDesignOptions lmi;                        // Lipschitz constant etc.
  Vector4 initial_estimate = Vector4::Zero();  // x_hat(0)
};

class FosoObserver final : public Observer {
 public:
  // Designs L by the full-order LMI. Throws std::runtime_error with the
  // design's message when it is not feasible.
  explicit FosoObserver(const FosoConfig& config);
  // An observer with a given gain L. Throws std::invalid_argument on
  // non-finite input.
  FosoObserver(const DiveModel& model, const Matrix42& L,
               const Vector4& initial_estimate = Vector4::Zero());

  std::string name() const override { return "foso"; }
  void reset(const Vector4& x0) override;
  Vector4 estimate(const Vector2& y) override;
  // Throws std::logic_error if no estimate was made since the last call.
  void propagate(const Vector2& u) override;

  const Matrix42& gain() const { return L_; }
  const std::optional<FosoDesign>& design() const { return design_; }

 private:
  DiveModel model_;
  Matrix42 L_ = Matrix42::Zero();
  std::optional<FosoDesign> design_;
  Vector4 x_hat_ = Vector4::Zero();
  Vector2 y_ = Vector2::Zero();
  bool have_sample_ = false;
};

}  // namespace auvdive
