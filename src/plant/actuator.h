// The elevators' servo model, shared by every plant: the held command is
// followed at most at the rate limit and never beyond the deflection
// limits. The paper plant applies it once per control period, the MuJoCo
// plant once per physics step to its servos' references and once per
// period for what it reports as applied.
#pragma once

#include "controllers/interfaces.h"

namespace auvdive {

// Moves the elevators from `fins` toward `cmd` by at most rate_limit * dt,
// inside the deflection limits ([bow, stern], rad; dt in s).
Vector2 slew_and_saturate(const Vector2& fins, const Vector2& cmd, const ActuatorLimits& lim,
                          double dt);

}  // namespace auvdive
