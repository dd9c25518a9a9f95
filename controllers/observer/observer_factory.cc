#include "controllers/observer/observer_factory.h"

#include <stdexcept>

#include "controllers/observer/foso.h"
#include "controllers/observer/roso.h"

namespace auvdive {

std::unique_ptr<Observer> make_observer(const ObserverConfig& c) {
  if (c.gain != "lmi" && c.gain != "paper") {
    throw std::invalid_argument("observer gain '" + c.gain + "': expected lmi or paper");
  }
  if (c.type == "truth") return std::make_unique<TruthObserver>();
  if (c.type == "roso") {
    RosoConfig rc;
    rc.model = c.model;
    rc.gain = c.gain == "paper" ? RosoGainChoice::kPaper : RosoGainChoice::kLmi;
    rc.lmi.lipschitz = c.lipschitz;
    rc.initial_estimate = c.initial_estimate;
    return std::make_unique<RosoObserver>(rc);
  }
  if (c.type == "foso") {
    FosoConfig fc;
    fc.model = c.model;
    fc.lmi.lipschitz = c.lipschitz;
    fc.initial_estimate = c.initial_estimate;
    return std::make_unique<FosoObserver>(fc);
  }
  throw std::invalid_argument("observer type '" + c.type + "': expected truth, roso or foso");
}

}  // namespace auvdive
