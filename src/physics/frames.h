// The one place where MuJoCo's z-up world meets the SNAME frame the
// controllers and logs speak.
//
// MuJoCo world: x forward along the course, y to port, z up; the mean free
// surface is the plane z = 0. The hull body carries three joints, in this
// order: slide along world x (surge), slide along world z (heave), hinge
// about the body's y axis through the body origin (pitch). Elevator hinges
// are about their body's y axis too. MuJoCo's right-hand rule about +y
// (port) turns the nose DOWN, so
//
//   depth  z     = -qpos_heave          (down +)
//   pitch  theta = -qpos_pitch          (nose-up +)
//   fin    delta = -qpos_fin            (leading edge up +: lift up at
//                                        positive angle of attack)
//
// SNAME (NED earth, body x forward, z down): the body-frame velocities are
// the earth velocities rotated by the pitch,
//
//   u = xdot cos(theta) - zdot sin(theta)
//   w = xdot sin(theta) + zdot cos(theta)     (zdot = d depth / dt)
//   q = d theta / dt = -qvel_pitch
//
// so heave velocity w is in the BODY frame, as in the paper's model.
#pragma once

#include "controllers/dive_model/dive_model.h"

namespace auvdive::physics {

// The vehicle's planar pose and velocity in SNAME terms.
struct SnamePose {
  double x = 0;      // earth position of the body origin along the course [m]
  double depth = 0;  // depth of the body origin below the mean surface, down + [m]
  double pitch = 0;  // theta, nose-up + [rad]
  double u = 0;      // surge velocity, body frame [m/s]
  double w = 0;      // heave velocity, body frame, down + [m/s]
  double q = 0;      // pitch rate, nose-up + [rad/s]

  // [w, q, z, theta], the paper's state order.
  Vector4 state() const { return {w, q, depth, pitch}; }
};

// The hull's generalized coordinates as MuJoCo stores them.
struct MujocoHullCoordinates {
  double qpos[3] = {0, 0, 0};  // surge x, heave z (up +), pitch angle about +y
  double qvel[3] = {0, 0, 0};
};

// MuJoCo hull coordinates to the SNAME pose.
SnamePose sname_from_mujoco(const MujocoHullCoordinates& c);

// The SNAME pose to MuJoCo hull coordinates (the inverse of the above).
MujocoHullCoordinates mujoco_from_sname(const SnamePose& p);

// A SNAME state [w, q, z, theta] with surge speed u at earth position x.
SnamePose pose_from_state(const Vector4& x, double u, double earth_x = 0.0);

// Elevator deflection (leading edge up +) from and to its hinge angle.
inline double fin_deflection_from_hinge(double qpos_fin) {
  return -qpos_fin;
}
inline double hinge_from_fin_deflection(double delta) {
  return -delta;
}

// A force and moment on the hull in the SNAME body frame about the body
// origin: X forward, Z down, M nose-up.
struct BodyWrench {
  double X = 0, Z = 0, M = 0;
  BodyWrench& operator+=(const BodyWrench& o) {
    X += o.X;
    Z += o.Z;
    M += o.M;
    return *this;
  }
};

// The generalized forces on the hull's three joints [surge, heave, pitch]
// that a body-frame wrench about the body origin exerts, at pitch theta.
void generalized_force_from_body_wrench(const BodyWrench& f, double pitch, double out[3]);

// Earth-frame (NED: x forward, z down) components of a body-frame vector
// (x forward, z down) at pitch theta, and back.
inline void earth_from_body(double pitch, double bx, double bz, double* ex, double* ez);
inline void body_from_earth(double pitch, double ex, double ez, double* bx, double* bz);

}  // namespace auvdive::physics

#include <cmath>

namespace auvdive::physics {

inline void earth_from_body(double pitch, double bx, double bz, double* ex, double* ez) {
  const double c = std::cos(pitch), s = std::sin(pitch);
  *ex = bx * c + bz * s;
  *ez = -bx * s + bz * c;
}

inline void body_from_earth(double pitch, double ex, double ez, double* bx, double* bz) {
  const double c = std::cos(pitch), s = std::sin(pitch);
  *bx = ex * c - ez * s;
  *bz = ex * s + ez * c;
}

}  // namespace auvdive::physics
