#include "src/plant/paper_plant.h"

#include <gtest/gtest.h>

#include <cmath>

#include "src/plant/paper_model.h"

namespace auvdive {
namespace {

constexpr double kDeg = M_PI / 180.0;

TEST(SlewAndSaturate, LimitsRateAndDeflection) {
  ActuatorLimits lim;  // 30, 25 deg, 5 deg/s
  const Vector2 a = slew_and_saturate(Vector2::Zero(), Vector2(1.0, -1.0), lim, 0.1);
  EXPECT_NEAR(a[0], 0.5 * kDeg, 1e-15);
  EXPECT_NEAR(a[1], -0.5 * kDeg, 1e-15);
  const Vector2 b = slew_and_saturate(Vector2(29.8 * kDeg, 0), Vector2(1.0, 0.1 * kDeg), lim, 0.1);
  EXPECT_NEAR(b[0], 30 * kDeg, 1e-15);
  EXPECT_NEAR(b[1], 0.1 * kDeg, 1e-15);
}

TEST(PaperModelPlant, StepsTheEulerModel) {
  PaperPlantConfig c;
  c.model = paper_model();
  PaperModelPlant p(c);
  const Vector4 x0(0.1, -0.02, 2.0, 0.01);
  p.reset(x0);
  const Vector2 u(0.3 * kDeg, -0.2 * kDeg);  // within one step of the rate limit
  ASSERT_TRUE(p.advance(u, 0.1));
  const Vector4 expected = c.model.A * x0 + c.model.g(x0) + c.model.B * u;
  EXPECT_TRUE(p.state().isApprox(expected, 1e-14));
  EXPECT_NEAR(p.time(), 0.1, 1e-15);
}

TEST(PaperModelPlant, WaveLoadMappings) {
  PaperPlantConfig c;
  c.model = paper_model();
  c.wave_load = [](double, const Vector4&) { return Vector2(1000.0, 500.0); };
  c.heave_mass = 5000.0;
  c.pitch_inertia = 10000.0;
  PaperModelPlant physical(c);
  physical.reset(Vector4::Zero());
  ASSERT_TRUE(physical.advance(Vector2::Zero(), 0.1));
  // Ts F / m into w, Ts M / I into q, nothing into z and theta
  EXPECT_NEAR(physical.state()[kHeaveVel], 0.1 * 1000 / 5000, 1e-15);
  EXPECT_NEAR(physical.state()[kPitchRate], 0.1 * 500 / 10000, 1e-15);
  EXPECT_EQ(physical.state()[kDepth], 0.0);

  c.mapping = WaveLoadMapping::kPaper;
  c.load_scale = 0.5;
  PaperModelPlant paper(c);
  paper.reset(Vector4::Zero());
  ASSERT_TRUE(paper.advance(Vector2::Zero(), 0.1));
  EXPECT_NEAR(paper.state()[kHeaveVel], 1e-4 * 0.5 * 1000, 1e-15);
  EXPECT_NEAR(paper.state()[kDepth], 1e-4 * 0.5 * 1000, 1e-15);
  EXPECT_NEAR(paper.state()[kPitch], 1e-4 * 0.5 * 500, 1e-15);
}

TEST(PaperModelPlant, NonFiniteStateIsAFailureNotACrash) {
  PaperPlantConfig c;
  c.model = paper_model();
  c.wave_load = [](double t, const Vector4&) {
    return Vector2(t > 0.25 ? std::nan("") : 0.0, 0.0);
  };
  PaperModelPlant p(c);
  p.reset(Vector4::Zero());
  bool ok = true;
  for (int k = 0; k < 10 && ok; ++k) ok = p.advance(Vector2::Zero(), 0.1);
  EXPECT_FALSE(ok);
  EXPECT_NE(p.failure().find("not finite"), std::string::npos) << p.failure();
}

}  // namespace
}  // namespace auvdive
