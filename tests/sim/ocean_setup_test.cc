// The scenario's sea and the paper plant's wave load.
#include "src/sim/ocean_setup.h"

#include <gtest/gtest.h>

#include <cmath>

#include "src/plant/paper_model.h"

namespace auvdive {
namespace {

Scenario paper_sea_scenario() {
  return parse_scenario(
      "name: sea\n"
      "waves:\n"
      "  spectrum: pierson-moskowitz\n"
      "  significant_height: 0.88\n"
      "  peak_period: 7.5\n"
      "  encounter_angle_deg: 45\n"
      "  seed: 9\n",
      "sea.yaml");
}

// The waves.* keys land in the sea specification the ocean module builds
// from (one struct, no copying field by field).
TEST(OceanSetupTest, SeaSpecFollowsTheScenario) {
  const Scenario s = parse_scenario(
      "waves:\n  spectrum: jonswap\n  period_convention: zero-crossing\n  jonswap_gamma: 2\n"
      "  components: 100\n  omega_min: 0.2\n  omega_max: 2\n  significant_height: 0.88\n"
      "  peak_period: 7.5\n  encounter_angle_deg: 45\n  seed: 9\n",
      "sea.yaml");
  const ocean::SeaSpec& spec = s.waves.sea;
  EXPECT_EQ(spec.spectrum, ocean::SpectrumType::kJonswap);
  EXPECT_EQ(spec.convention, ocean::PeriodConvention::kZeroCrossing);
  EXPECT_EQ(spec.significant_height, 0.88);
  EXPECT_EQ(spec.period, 7.5);
  EXPECT_EQ(spec.jonswap_gamma, 2.0);
  EXPECT_NEAR(spec.heading, M_PI / 4, 1e-15);
  EXPECT_EQ(spec.components, 100);
  EXPECT_EQ(spec.omega_min, 0.2);
  EXPECT_EQ(spec.omega_max, 2.0);
  EXPECT_EQ(spec.seed, 9u);
  EXPECT_THROW(parse_scenario("waves: {spectrum: bretschneider}\n", "sea.yaml"), ScenarioError);
}

TEST(OceanSetupTest, CalmWhenTheSpectrumIsNone) {
  Scenario s = paper_sea_scenario();
  s.waves.sea.spectrum = ocean::SpectrumType::kNone;
  const auto waves = make_wave_field(s);
  EXPECT_TRUE(waves->is_calm());
  EXPECT_FALSE(paper_plant_wave_load(s, waves));  // no load function at all
  s.waves.sea.spectrum = ocean::SpectrumType::kPiersonMoskowitz;
  EXPECT_EQ(make_wave_field(s)->components().size(), 271u);
}

// The load function is the Morison wave share on the scenario's hull with
// the CG at x = speed t and the state's depth, pitch, w and q.
TEST(OceanSetupTest, PaperPlantLoadIsTheMorisonWaveShare) {
  const Scenario s = paper_sea_scenario();
  const auto waves = make_wave_field(s);
  const WaveLoadFn load = paper_plant_wave_load(s, waves);
  ASSERT_TRUE(load);
  const ocean::HullStrips strips = hull_strips_from(s);
  ASSERT_EQ(strips.x.size(), 16u);
  const Vector4 x(0.1, -0.02, 3.5, 0.03);
  for (double t : {0.0, 10.0, 55.5}) {
    ocean::HullMotion m;
    m.x = 1.832 * t;
    m.depth = 3.5;
    m.pitch = 0.03;
    m.w = 0.1;
    m.q = -0.02;
    const ocean::HullLoad ref = ocean::morison_wave_load(*waves, strips, {0.65, 1.95}, m, t);
    const Vector2 zm = load(t, x);
    EXPECT_DOUBLE_EQ(zm[0], ref.heave_force);
    EXPECT_DOUBLE_EQ(zm[1], ref.pitch_moment);
  }
}

// The paper's sea on a 5.94 m x 0.99 m hull at 3.5 m: heave force and
// pitch moment of the order the reference's quick estimate gives (1.5 kN
// and 0.7 kN m std), over ten minutes at the control period.
TEST(OceanSetupTest, PaperSeaLoadsAreKilonewtons) {
  const Scenario s = paper_sea_scenario();
  const WaveLoadFn load = paper_plant_wave_load(s, make_wave_field(s));
  double z2 = 0, m2 = 0;
  int n = 0;
  for (double t = 0; t < 600; t += 0.1, ++n) {
    const Vector2 zm = load(t, Vector4(0, 0, 3.5, 0));
    z2 += zm[0] * zm[0];
    m2 += zm[1] * zm[1];
  }
  EXPECT_GT(std::sqrt(z2 / n), 1000.0);
  EXPECT_LT(std::sqrt(z2 / n), 2500.0);
  EXPECT_GT(std::sqrt(m2 / n), 300.0);
  EXPECT_LT(std::sqrt(m2 / n), 1500.0);
}

}  // namespace
}  // namespace auvdive
