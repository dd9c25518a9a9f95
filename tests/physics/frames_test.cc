// The MuJoCo <-> SNAME conversion: depth, pitch and heave-velocity signs,
// checked against where MuJoCo itself puts the hull, and the generalized
// forces checked against mj_applyFT.
#include "src/physics/frames.h"

#include <gtest/gtest.h>

#include <cmath>

#include "src/physics/mujoco_plant.h"

namespace auvdive::physics {
namespace {

const std::string kModel = std::string(AUVDIVE_SOURCE_DIR) + "/models/dolphin_mk2.xml";

TEST(Frames, DepthIsDownPositive) {
  MujocoHullCoordinates c;
  c.qpos[1] = -3.5;  // 3.5 m below the surface in MuJoCo's z-up world
  EXPECT_DOUBLE_EQ(sname_from_mujoco(c).depth, 3.5);
}

TEST(Frames, SinkingIsPositiveHeaveVelocity) {
  MujocoHullCoordinates c;
  c.qvel[1] = -0.2;  // moving down at 0.2 m/s, level
  const SnamePose p = sname_from_mujoco(c);
  EXPECT_NEAR(p.w, 0.2, 1e-15);
  EXPECT_NEAR(p.u, 0.0, 1e-15);
}

TEST(Frames, HeaveVelocityIsInTheBodyFrame) {
  // Nose up by theta, moving horizontally at U: the body sees the flow
  // from above-ahead, i.e. w = U sin(theta) > 0 (and depth rate
  // zdot = w cos - u sin = 0).
  const double theta = 0.1, U = 1.832;
  MujocoHullCoordinates c;
  c.qpos[2] = -theta;
  c.qvel[0] = U;
  const SnamePose p = sname_from_mujoco(c);
  EXPECT_NEAR(p.pitch, theta, 1e-15);
  EXPECT_NEAR(p.w, U * std::sin(theta), 1e-12);
  EXPECT_NEAR(p.u, U * std::cos(theta), 1e-12);
}

TEST(Frames, RoundTrip) {
  SnamePose p;
  p.x = 12.0;
  p.depth = 3.2;
  p.pitch = -0.07;
  p.u = 1.8;
  p.w = 0.05;
  p.q = -0.02;
  const SnamePose r = sname_from_mujoco(mujoco_from_sname(p));
  EXPECT_NEAR(r.x, p.x, 1e-12);
  EXPECT_NEAR(r.depth, p.depth, 1e-12);
  EXPECT_NEAR(r.pitch, p.pitch, 1e-12);
  EXPECT_NEAR(r.u, p.u, 1e-12);
  EXPECT_NEAR(r.w, p.w, 1e-12);
  EXPECT_NEAR(r.q, p.q, 1e-12);
}

TEST(Frames, PositivePitchRaisesTheNoseInMujoco) {
  ModelPtr m = load_mjcf(kModel);
  DataPtr d(mj_makeData(m.get()));
  const VehicleParams p = load_vehicle_params(m.get(), kModel);
  SnamePose pose;
  pose.depth = 3.5;
  pose.pitch = 0.1;
  write_pose(p, pose, d.get());
  mj_kinematics(m.get(), d.get());
  const int nose = mj_name2id(m.get(), mjOBJ_GEOM, "nose");
  const int bow = mj_name2id(m.get(), mjOBJ_BODY, "bow_plane");
  // The nose is forward of the origin: nose-up puts it above the origin's height.
  EXPECT_GT(d->geom_xpos[3 * nose + 2], -3.5 + 0.1 * 1.0);
  EXPECT_NEAR(d->xpos[3 * 1 + 2], -3.5, 1e-12);  // hull body origin
  EXPECT_GT(d->xpos[3 * bow + 2], -3.5);
  EXPECT_NEAR(read_pose(p, d.get()).pitch, 0.1, 1e-12);
}

TEST(Frames, PositiveFinDeflectionRaisesTheLeadingEdge) {
  ModelPtr m = load_mjcf(kModel);
  DataPtr d(mj_makeData(m.get()));
  const VehicleParams p = load_vehicle_params(m.get(), kModel);
  d->qpos[p.fins[kBowFin].joint_qpos] = hinge_from_fin_deflection(0.2);
  mj_kinematics(m.get(), d.get());
  const int bow = mj_name2id(m.get(), mjOBJ_BODY, "bow_plane");
  // The fin's chord axis (its local x) points up at the front.
  const double chord_z = d->xmat[9 * bow + 6];  // world z of the local x axis
  EXPECT_NEAR(chord_z, std::sin(0.2), 1e-12);
  EXPECT_DOUBLE_EQ(fin_deflection_from_hinge(d->qpos[p.fins[kBowFin].joint_qpos]), 0.2);
}

TEST(Frames, GeneralizedForcesMatchMujocoApplyFT) {
  ModelPtr m = load_mjcf(kModel);
  DataPtr d(mj_makeData(m.get()));
  const VehicleParams p = load_vehicle_params(m.get(), kModel);
  SnamePose pose;
  pose.depth = 3.0;
  pose.pitch = 0.15;
  write_pose(p, pose, d.get());
  mj_kinematics(m.get(), d.get());
  mj_comPos(m.get(), d.get());
  // A body-frame force (X, Z) at body point (xb, zb) (SNAME, z down).
  const double X = 120.0, Z = -800.0, xb = 1.3, zb = 0.2;
  BodyWrench w;
  w.X = X;
  w.Z = Z;
  w.M = zb * X - xb * Z;
  double ours[3];
  generalized_force_from_body_wrench(w, pose.pitch, ours);
  // The same force in MuJoCo's world at the world point.
  double ex, ez, px, pz;
  earth_from_body(pose.pitch, X, Z, &ex, &ez);
  earth_from_body(pose.pitch, xb, zb, &px, &pz);
  const mjtNum force[3] = {ex, 0.0, -ez};
  const mjtNum torque[3] = {0, 0, 0};
  const mjtNum point[3] = {px, 0.0, -3.0 - pz};
  std::vector<mjtNum> qfrc(m->nv, 0.0);
  mj_applyFT(m.get(), d.get(), force, torque, point, 1, qfrc.data());
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(ours[i], qfrc[p.dof_surge + i], 1e-9) << i;
}

}  // namespace
}  // namespace auvdive::physics
