#include "src/physics/frames.h"

#include <cmath>

namespace auvdive::physics {

SnamePose sname_from_mujoco(const MujocoHullCoordinates& c) {
  SnamePose p;
  p.x = c.qpos[0];
  p.depth = -c.qpos[1];
  p.pitch = -c.qpos[2];
  // Earth velocities in NED, then rotated into the body frame.
  const double xdot = c.qvel[0];
  const double depth_rate = -c.qvel[1];
  body_from_earth(p.pitch, xdot, depth_rate, &p.u, &p.w);
  p.q = -c.qvel[2];
  return p;
}

MujocoHullCoordinates mujoco_from_sname(const SnamePose& p) {
  MujocoHullCoordinates c;
  c.qpos[0] = p.x;
  c.qpos[1] = -p.depth;
  c.qpos[2] = -p.pitch;
  double xdot, depth_rate;
  earth_from_body(p.pitch, p.u, p.w, &xdot, &depth_rate);
  c.qvel[0] = xdot;
  c.qvel[1] = -depth_rate;
  c.qvel[2] = -p.q;
  return c;
}

SnamePose pose_from_state(const Vector4& x, double u, double earth_x) {
  SnamePose p;
  p.x = earth_x;
  p.w = x[kHeaveVel];
  p.q = x[kPitchRate];
  p.depth = x[kDepth];
  p.pitch = x[kPitch];
  p.u = u;
  return p;
}

void generalized_force_from_body_wrench(const BodyWrench& f, double pitch, double out[3]) {
  // The slides are along world x and z (z up), the hinge about world +y
  // (port) through the body origin: force in NED, then z and the moment
  // change sign.
  double fx, fz_down;
  earth_from_body(pitch, f.X, f.Z, &fx, &fz_down);
  out[0] = fx;
  out[1] = -fz_down;
  out[2] = -f.M;
}

}  // namespace auvdive::physics
