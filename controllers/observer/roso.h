// The reduced-order state observer ROSO (Yao, Yang & Peng 2017, Sec. 2.1)
// in the form that needs no y(k+1).
//
// The paper's Eq. 2 updates z1_hat(k+1) from y(k+1). With chi(k) =
// z1_hat(k) - G y(k), substituting z1_hat = chi + G y into Eq. 2 gives the
// same estimates from y(k) alone:
//
//   chi(k+1) = (A11 - G A21) chi(k) + (C_perp - G C) g(x_hat(k))
//              + ((A11 - G A21) G + A12 - G A22) y(k) + (B1 - G B2) u(k)
//   x_hat(k) = T^-1 [chi(k) + G y(k); y(k)]
//
// (the G y(k+1) of Eq. 2 cancels against the -G y(k+1) of chi(k+1)).
// The measured coordinates of the estimate are the measurement itself.
#pragma once

#include <optional>

#include "controllers/interfaces.h"
#include "controllers/observer/lmi.h"

namespace auvdive {

enum class RosoGainChoice {
  kLmi,    // designed by LMI (5) at construction (min gamma1)
  kPaper,  // the printed G = [0.7880 1.2135; 1.3007 3.2259]
};

struct RosoConfig {
  DiveModel model;
  RosoGainChoice gain = RosoGainChoice::kLmi;
  LmiDesignOptions lmi;                        // Lipschitz constant etc., used by kLmi
  Vector4 initial_estimate = Vector4::Zero();  // x_hat(0); only its unmeasured part is used
};

class RosoObserver final : public Observer {
 public:
  // Partitions the model with T = [C_perp; C] and designs or takes the gain.
  // Throws std::invalid_argument on a bad model and std::runtime_error with
  // the design's message when the LMI design is not feasible.
  explicit RosoObserver(const RosoConfig& config);
  // An observer with a given gain G and transform T.
  RosoObserver(const DiveModel& model, const Matrix4& T, const Matrix2& G,
               const Vector4& initial_estimate = Vector4::Zero());

  std::string name() const override { return "roso"; }
  void reset(const Vector4& x0) override;
  Vector4 estimate(const Vector2& y) override;
  // Throws std::logic_error if no estimate was made since the last call.
  void propagate(const Vector2& u) override;

  const Matrix2& gain() const { return G_; }
  const RosoPartition& partition() const { return part_; }
  // The LMI design, when the gain came from one.
  const std::optional<RosoDesign>& design() const { return design_; }

 private:
  void set_gain(const Matrix2& G);

  DiveModel model_;
  RosoPartition part_;
  Matrix2 G_ = Matrix2::Zero();
  std::optional<RosoDesign> design_;
  // the update's matrices, fixed by G
  Matrix2 A_err_;  // A11 - G A21
  Matrix24 N_;     // C_perp - G C
  Matrix2 K_y_;    // (A11 - G A21) G + A12 - G A22
  Matrix2 K_u_;    // B1 - G B2
  // the state
  Vector2 z1_initial_ = Vector2::Zero();
  Vector2 chi_ = Vector2::Zero();
  bool chi_set_ = false;      // chi(0) needs y(0)
  bool have_sample_ = false;  // estimate() since the last propagate()
  Vector2 y_ = Vector2::Zero();
  Vector4 x_hat_ = Vector4::Zero();
};

}  // namespace auvdive
