// Building an observer by name, for the closed loop and the command line.
#pragma once

#include <memory>
#include <string>

#include "controllers/interfaces.h"

namespace auvdive {

struct ObserverConfig {
  std::string type = "roso";  // truth | roso | foso
  std::string gain = "lmi";   // lmi | paper; foso ignores it (the paper gives no FOSO gain)
  DiveModel model;
  double lipschitz = 0.01;  // Lg of the LMI designs
  Vector4 initial_estimate = Vector4::Zero();
};

// The largest Lipschitz constant for which both LMI designs (ROSO and FOSO)
// are feasible with the paper's model, found by bisection with
// `auvdive design-observer --set observer.lipschitz=...` (ROSO 0.10203,
// FOSO 0.10192; tests/observer check both sides).
constexpr double kLargestFeasibleLipschitz = 0.1019;

// The observer the config names. Throws std::invalid_argument on an
// unknown type or gain, std::runtime_error if an LMI design is infeasible
// (the message says why).
std::unique_ptr<Observer> make_observer(const ObserverConfig& config);

}  // namespace auvdive
