// Builds the loop's parts (plant, observers, controller) from a scenario.
#pragma once

#include <memory>

#include "src/ocean/wave_field.h"
#include "src/sim/closed_loop.h"

namespace auvdive {

// The prediction/design model the controllers and observers use: the
// paper's (or the paper's with g switched off, controller.prediction_model
// = linear).
DiveModel controller_model(const Scenario& s);

// Throws ScenarioError for combinations that cannot be built and
// std::runtime_error when a part fails to build (an MJCF that does not
// load, an observer design that fails); the messages name the cause.
LoopParts make_loop_parts(const Scenario& s, std::shared_ptr<const ocean::WaveField> waves);

}  // namespace auvdive
