// Buoyancy of hull strips and of the snorkel mast near the free surface,
// smooth in depth so that nothing spikes as the vehicle breaks the surface.
#pragma once

namespace auvdive::physics {

// The submerged part of a circle of radius r whose centre lies h below the
// local free surface (h < -r: dry, h > r: fully submerged).
struct CircleSubmergence {
  double area = 0;      // r^2 (a - sin a) / 2 with a = 2 acos(-h / r) [m^2]
  double fraction = 0;  // area / (pi r^2)
  double centroid = 0;  // depth of the submerged area's centroid below the centre [m]
};
CircleSubmergence submerged_circle(double radius, double h);

// A C1 clamp of x to [0, 1]: exact outside [-eps, eps] and [1 - eps, 1 + eps],
// a quadratic blend inside.
double smooth_unit_clamp(double x, double eps);

// The submerged part of a vertical strut of length `length` whose base is
// h_base below the local surface (the top is length * cos(pitch) higher).
struct StrutSubmergence {
  double length = 0;  // submerged length from the base [m]
};
StrutSubmergence submerged_strut(double length, double h_base, double cos_pitch, double eps);

}  // namespace auvdive::physics
