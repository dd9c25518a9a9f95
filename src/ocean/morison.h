// Morison strip loads on a slender hull in waves: relative-velocity
// cross-flow drag and fluid-acceleration inertia, integrated over strips.
//
// The body's own added mass belongs to the body (in MuJoCo: joint
// armature; for the paper plant: the effective mass), so the inertia term
// here acts on the FLUID acceleration only: dZ = rho Cm A dw_fluid dx with
// Cm = 1 + Ca (Froude-Krylov plus diffraction), never Cm (dw_fluid - dw_body).
#pragma once

#include <vector>

#include "src/ocean/wave_field.h"

namespace auvdive::ocean {

inline constexpr double kWaterDensity = 1025.0;  // sea water [kg/m^3]
inline constexpr double kGravity = 9.81;         // [m/s^2]

// The hull cut into strips, in the body frame.
struct HullStrips {
  std::vector<double> x;         // station, forward of the CG + [m]
  std::vector<double> diameter;  // local diameter [m]
  std::vector<double> dx;        // strip length [m]
};

// n equal strips over `length`, centred on the CG, with a shaped profile:
// elliptic nose over the first `nose_fraction` of the length and a conical
// tail over the last `tail_fraction` (0 and 0 give a plain cylinder).
HullStrips make_hull_strips(double length, double diameter, int n, double nose_fraction = 0.0,
                            double tail_fraction = 0.0);

struct MorisonCoefficients {
  double drag = 0.65;     // Cd on the local diameter
  double inertia = 1.95;  // Cm = 1 + Ca on the fluid acceleration
};

// The vehicle's pose and velocity in SNAME (depth, w down +; pitch, q nose-up +).
struct HullMotion {
  double x = 0;      // earth position of the CG along the course [m]
  double depth = 0;  // depth of the CG [m]
  double pitch = 0;  // [rad]
  double u = 0;      // surge velocity [m/s] (unused by the vertical loads)
  double w = 0;      // heave velocity, body frame, down + [m/s]
  double q = 0;      // pitch rate [rad/s]
};

// The vertical Morison force on one strip, DOWN + [N]: drag on the relative
// velocity w_rel = w_fluid - w_body and inertia on the fluid acceleration.
double morison_strip_force(double diameter, double dx, double w_rel, double dw_fluid,
                           const MorisonCoefficients& c, double rho = kWaterDensity);

// The axial (along the hull) wave inertia on one strip, forward + [N]:
// the Froude-Krylov force of the undisturbed wave's pressure gradient over
// the strip's volume, rho A dx du_axial (linear waves: -dp/dx = rho du/dt),
// plus the strip's share of the body's surge added mass on the fluid's
// acceleration, rho Ca_axial A dx du_axial, with A = pi D^2 / 4. As for
// the cross-flow inertia, the body's own acceleration belongs to the body
// (its added mass is part of the mass matrix), so only the fluid's
// acceleration du_axial appears here.
double axial_wave_inertia_force(double diameter, double dx, double du_axial, double ca_axial,
                                double rho = kWaterDensity);

struct HullLoad {
  double heave_force = 0;   // Z, down + [N]
  double pitch_moment = 0;  // M, nose-up + [N m]; M = -sum(x dZ)
};

// The fraction of a circular section of `radius` under water when its
// centre is `depth_below_surface` below the local free surface:
// (alpha - sin alpha) / (2 pi), alpha = 2 acos(-h/r); 1 below, 0 above.
double submerged_fraction(double depth_below_surface, double radius);

// Heave force and pitch moment from waves on the whole hull at time t.
// Strip j sits at earth x = m.x + x_j cos(pitch), depth m.depth - x_j
// sin(pitch), y = 0; the fluid velocity and acceleration are projected on
// the body's z axis (sin(pitch), cos(pitch)) in (x, down) and the body's
// velocity there is w - x_j q. A strip that breaks the local surface
// (depth + eta < D/2) carries its submerged_fraction of the load (a
// first-order near-surface correction; 1 for a submerged hull). Throws
// std::invalid_argument if the strip arrays differ in length.
HullLoad morison_hull_load(const WaveField& waves, const HullStrips& strips,
                           const MorisonCoefficients& c, const HullMotion& m, double t);

// The part of the Morison load the waves add: morison_hull_load in `waves`
// minus the same motion in still water (that is, minus the still-water
// cross-flow drag -1/2 rho Cd D w_b |w_b| on each strip). For plants whose
// own model already damps the body's motion in still water (the paper's
// g(x)), so that cross-flow drag is not counted twice. Zero in a calm sea.
HullLoad morison_wave_load(const WaveField& waves, const HullStrips& strips,
                           const MorisonCoefficients& c, const HullMotion& m, double t);

}  // namespace auvdive::ocean
