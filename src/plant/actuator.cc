#include "src/plant/actuator.h"

#include <algorithm>

namespace auvdive {

Vector2 slew_and_saturate(const Vector2& fins, const Vector2& cmd, const ActuatorLimits& lim,
                          double dt) {
  const Vector2 limit = lim.deflection_limit();
  const double max_step = lim.rate_limit * dt;
  Vector2 out;
  for (int i = 0; i < 2; ++i) {
    const double step = std::clamp(cmd[i] - fins[i], -max_step, max_step);
    out[i] = std::clamp(fins[i] + step, -limit[i], limit[i]);
  }
  return out;
}

}  // namespace auvdive
