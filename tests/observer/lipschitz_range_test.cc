// The documented range of observer.lipschitz: both LMI designs are
// feasible just below kLargestFeasibleLipschitz and neither just above it
// (with the paper's model).
#include <gtest/gtest.h>

#include <stdexcept>

#include "controllers/observer/observer_factory.h"
#include "src/plant/paper_model.h"

namespace auvdive {
namespace {

TEST(LipschitzRange, BothDesignsAreFeasibleJustBelowTheLimitAndNeitherJustAbove) {
  ObserverConfig c;
  c.model = paper_model();
  c.gain = RosoGainChoice::kLmi;
  for (ObserverType type : {ObserverType::kRoso, ObserverType::kFoso}) {
    c.type = type;
    c.lipschitz = 0.98 * kLargestFeasibleLipschitz;
    EXPECT_NO_THROW(make_observer(c)) << static_cast<int>(type);
    c.lipschitz = 1.02 * kLargestFeasibleLipschitz;
    EXPECT_THROW(make_observer(c), std::runtime_error) << static_cast<int>(type);
  }
}

}  // namespace
}  // namespace auvdive
