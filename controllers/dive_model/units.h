// The one pair of angle conversions: radians inside and in files, degrees
// only where a person reads or writes them (keys ending _deg, figures, HUD).
#pragma once

#include <numbers>

namespace auvdive {

inline constexpr double kDegToRad = std::numbers::pi / 180.0;
inline constexpr double kRadToDeg = 180.0 / std::numbers::pi;

}  // namespace auvdive
