// A MuJoCo blow-up is reported at the time it happened (MuJoCo resets the
// data, its clock included, inside mj_step on a bad acceleration).
#include <gtest/gtest.h>

#include <string>

#include "src/physics/mujoco_plant.h"

namespace auvdive::physics {
namespace {

TEST(MujocoFailureTime, ABlowUpNamesTheTimeItHappenedNotTheResetClock) {
  MujocoPlantConfig c;
  c.model_path = std::string(AUVDIVE_SOURCE_DIR) + "/models/dolphin_mk2.xml";
  c.speed = 1.832;
  MujocoPlant plant(c);
  plant.reset(Vector4(0, 0, 3.5, 0));
  // A quarter of a second of normal running.
  for (int k = 0; k < 250; ++k) ASSERT_TRUE(plant.step(Vector2::Zero())) << plant.failure();
  const double t_before = plant.time();
  ASSERT_NEAR(t_before, 0.25, 1e-9);
  // Then an absurd pitch rate: the next step's acceleration is not usable.
  SnamePose p = plant.pose();
  p.q = 1e9;  // below MuJoCo's bad-velocity bound (1e10): the acceleration is what fails
  plant.set_pose(p);
  EXPECT_FALSE(plant.step(Vector2::Zero()));
  // MuJoCo did reset the data, clock included: reading it now gives the
  // wrong time (what the status used to say).
  EXPECT_LT(plant.time(), 0.01);
  const std::string failure = plant.failure();
  ASSERT_NE(failure.find("MuJoCo reported a bad"), std::string::npos) << failure;
  EXPECT_NE(failure.find("near t = 0.251 s"), std::string::npos) << failure;
}

}  // namespace
}  // namespace auvdive::physics
