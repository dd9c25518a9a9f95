// Offset-free PC-NMOL: the paper's predictive controller (pc_nmol.h) with
// the wave load estimated as an input disturbance by an augmented Kalman
// observer (disturbance_observer.h) and used in the prediction.
//
// Each sample k:
//   1. the observer's time update with u(k-1), the input applied over
//      [k-1, k) (from the second sample on; at the first it starts from the
//      loop's estimate x_hat(0) with no disturbance), then its measurement
//      update with y(k);
//   2. the disturbance model run forward over the horizon (constant: the
//      estimate held; wave: bias held, resonator propagated) gives the
//      state increments Bd d(k+i);
//   3. PC-NMOL plans from the observer's own state estimate with those
//      increments in its free response.
//
// The state comes from this observer, not from the loop's (ROSO's
// estimate of w and q is biased by the disturbance it does not model, and
// the offset-free property needs the estimate and the disturbance to come
// from one observer): the loop's estimate is used at the first sample
// only, and whole when the measurement is not finite (then the step is
// the paper's, without disturbance).
#pragma once

#include <functional>

#include "controllers/interfaces.h"
#include "controllers/mpc/disturbance_observer.h"
#include "controllers/mpc/pc_nmol.h"

namespace auvdive {

class OffsetFreePcNmolController final : public Controller {
 public:
  // `measured` returns the measurement y(k) = [depth, pitch] of the sample
  // being decided. Throws std::invalid_argument for a bad configuration
  // (either part's, or a disturbance model of none, or no measurement),
  // std::runtime_error for an observer design that fails its checks.
  OffsetFreePcNmolController(PcNmolConfig mpc, const DisturbanceObserverConfig& observer,
                             std::function<Vector2()> measured);
  std::string name() const override { return "pc-nmol"; }
  void reset() override;
  // Throws std::invalid_argument only if in.reference is null.
  ControlOutput step(const ControlInput& in) override;

  const PcNmolController& mpc() const { return mpc_; }
  const DisturbanceObserver& observer() const { return observer_; }

 private:
  PcNmolController mpc_;
  DisturbanceObserver observer_;
  std::function<Vector2()> measured_;
  Eigen::Matrix<double, 4, Eigen::Dynamic> forecast_;
  bool started_ = false;
};

}  // namespace auvdive
