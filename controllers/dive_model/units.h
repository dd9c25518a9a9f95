// Degrees and radians: the one pair of conversion constants (files and
// the HUD speak degrees, the code radians).
#pragma once

#include <cmath>

namespace auvdive {

constexpr double kDegToRad = M_PI / 180.0;
constexpr double kRadToDeg = 180.0 / M_PI;

}  // namespace auvdive
