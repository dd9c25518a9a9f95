// Building a designed observer (ROSO or FOSO) from one configuration, for
// the closed loop and the command line.
#pragma once

#include <memory>

#include "controllers/interfaces.h"
#include "controllers/observer/roso.h"

namespace auvdive {

// The observers a run can use. kTruth is full state feedback: the loop
// feeds it the plant's true state, so make_observer does not build it.
enum class ObserverType { kTruth, kRoso, kFoso };

struct ObserverConfig {
  ObserverType type = ObserverType::kRoso;
  RosoGainChoice gain = RosoGainChoice::kLmi;  // FOSO ignores it (the paper gives no FOSO gain)
  DiveModel model;
  double lipschitz = 0.01;  // Lg of the LMI designs
  Vector4 initial_estimate = Vector4::Zero();
};

// The largest Lipschitz constant for which both LMI designs (ROSO and FOSO)
// are feasible with the paper's model, found by bisection with
// `auvdive design-observer --set observer.lipschitz=...` (ROSO 0.10203,
// FOSO 0.10192; tests/observer check both sides).
constexpr double kLargestFeasibleLipschitz = 0.1019;

// The ROSO or FOSO the config names. Throws std::invalid_argument for
// kTruth, std::runtime_error if an LMI design is infeasible (the message
// says why).
std::unique_ptr<Observer> make_observer(const ObserverConfig& config);

}  // namespace auvdive
