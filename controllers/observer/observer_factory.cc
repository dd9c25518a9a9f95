#include "controllers/observer/observer_factory.h"

#include <stdexcept>

#include "controllers/observer/foso.h"

namespace auvdive {

std::unique_ptr<Observer> make_observer(const ObserverConfig& c) {
  switch (c.type) {
    case ObserverType::kRoso: {
      RosoConfig rc;
      rc.model = c.model;
      rc.gain = c.gain;
      rc.lmi.lipschitz = c.lipschitz;
      rc.initial_estimate = c.initial_estimate;
      return std::make_unique<RosoObserver>(rc);
    }
    case ObserverType::kFoso: {
      FosoConfig fc;
      fc.model = c.model;
      fc.lmi.lipschitz = c.lipschitz;
      fc.initial_estimate = c.initial_estimate;
      return std::make_unique<FosoObserver>(fc);
    }
    case ObserverType::kTruth:
      break;
  }
  throw std::invalid_argument("the truth observer is the plant's state: the closed loop feeds it");
}

}  // namespace auvdive
