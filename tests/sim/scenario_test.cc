#include "src/sim/scenario.h"

#include <gtest/gtest.h>

#include <cmath>

namespace auvdive {
namespace {

constexpr double kDeg = M_PI / 180.0;

std::string error_of(const std::string& yaml, const std::vector<Override>& o = {}) {
  try {
    parse_scenario(yaml, "test.yaml", o);
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "";
}

TEST(Scenario, DefaultsAndDegrees) {
  const Scenario s =
      parse_scenario("constraints: {bow_limit_deg: 20, fin_rate_limit_deg_s: 4}", "test.yaml");
  EXPECT_NEAR(s.constraints.bow_limit, 20 * kDeg, 1e-15);
  EXPECT_NEAR(s.constraints.fin_rate_limit, 4 * kDeg, 1e-15);
  EXPECT_NEAR(s.constraints.stern_limit, 25 * kDeg, 1e-15);  // default
  EXPECT_EQ(s.duration, 100.0);
  EXPECT_EQ(s.depth_ref(50.0), 3.5);
}

TEST(Scenario, UnknownKeyIsNamedWithItsPath) {
  const std::string e = error_of("controller:\n  horizn: 30\n");
  EXPECT_NE(e.find("test.yaml"), std::string::npos) << e;
  EXPECT_NE(e.find("controller.horizn"), std::string::npos) << e;
  EXPECT_NE(e.find("unknown key"), std::string::npos) << e;
  EXPECT_NE(e.find("horizon"), std::string::npos) << e;  // lists the valid keys
}

TEST(Scenario, WrongTypeAndOutOfRange) {
  std::string e = error_of("controller: {horizon: thirty}");
  EXPECT_NE(e.find("controller.horizon: expected an integer"), std::string::npos) << e;
  e = error_of("controller: {horizon: 2.5}");
  EXPECT_NE(e.find("controller.horizon"), std::string::npos) << e;
  e = error_of("duration: -3");
  EXPECT_NE(e.find("duration: expected a number in (0, 1000000]"), std::string::npos) << e;
  e = error_of("controller: {type: lqr}");
  EXPECT_NE(e.find("one of 'pid' 'pc-nmol' 'npc'"), std::string::npos) << e;
  e = error_of("plant: 3");
  EXPECT_NE(e.find("plant: expected a mapping"), std::string::npos) << e;
  e = error_of("constraints: {depth_min: 6}");
  EXPECT_NE(e.find("depth_min must be below"), std::string::npos) << e;
  e = error_of("a: [unclosed");
  EXPECT_NE(e.find("not valid YAML"), std::string::npos) << e;
}

TEST(Scenario, PitchBackoffIsInDegreesAndBelowTheBound) {
  const Scenario s = parse_scenario("controller: {pitch_backoff_deg: 1}", "test.yaml");
  EXPECT_NEAR(s.controller.pitch_backoff, 1 * kDeg, 1e-15);
  const std::string e = error_of("controller: {pitch_backoff_deg: 5}");
  EXPECT_NE(e.find("controller.pitch_backoff_deg must be below constraints.pitch_limit_deg"),
            std::string::npos)
      << e;
}

TEST(Scenario, OverridesNestedKeys) {
  const Scenario s = parse_scenario(
      "controller: {type: pid}", "test.yaml",
      {parse_override("controller.pid.depth_kp=0.3"), parse_override("waves.seed=42"),
       parse_override("reference.depth=[[0, 1], [10, 2.5]]"),
       parse_override("constraints.pitch_limit_deg=4")});
  EXPECT_EQ(s.controller.pid.depth_kp, 0.3);
  EXPECT_EQ(s.waves.seed, 42);
  EXPECT_NEAR(s.constraints.pitch_limit, 4 * kDeg, 1e-15);
  EXPECT_NEAR(s.depth_ref(5.0), 1.75, 1e-12);
  EXPECT_EQ(s.depth_ref(20.0), 2.5);
}

TEST(Scenario, OverrideErrorsNameTheKey) {
  EXPECT_NE(error_of("", {parse_override("controller.horizn=3")}).find("controller.horizn"),
            std::string::npos);
  EXPECT_NE(error_of("", {parse_override("controller.horizon=x")})
                .find("controller.horizon: expected an integer"),
            std::string::npos);
  EXPECT_THROW(parse_override("no-equals-sign"), ScenarioError);
}

TEST(Scenario, ResolvedYamlRoundTrips) {
  const Scenario a = parse_scenario(
      "name: x\nreference: {depth: [[0, 1], [20, 3.5]], pitch_deg: 1}\n"
      "constraints: {bow_limit_deg: 30}\nwaves: {spectrum: jonswap}\n",
      "test.yaml");
  const std::string yaml = scenario_to_yaml(a);
  const Scenario b = parse_scenario(yaml, "resolved.yaml");
  EXPECT_EQ(scenario_to_yaml(b), yaml);
  EXPECT_NE(yaml.find("bow_limit_deg: 30\n"), std::string::npos) << yaml;
  EXPECT_EQ(b.reference.depth.size(), 2u);
  EXPECT_EQ(b.waves.spectrum, "jonswap");
  EXPECT_NEAR(b.reference.pitch, 1 * kDeg, 1e-15);
}

TEST(Scenario, PaperPlantNeedsTheModelsSamplePeriod) {
  EXPECT_NE(error_of("controller: {period: 0.05}").find("controller.period"), std::string::npos);
}

}  // namespace
}  // namespace auvdive
