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
  EXPECT_NEAR(s.constraints.actuator.bow_limit, 20 * kDeg, 1e-15);
  EXPECT_NEAR(s.constraints.actuator.rate_limit, 4 * kDeg, 1e-15);
  EXPECT_NEAR(s.constraints.actuator.stern_limit, 25 * kDeg, 1e-15);  // default
  EXPECT_EQ(s.duration, 100.0);
  EXPECT_EQ(s.reference.depth_at(50.0), 3.5);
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
  EXPECT_EQ(s.waves.sea.seed, 42u);
  EXPECT_NEAR(s.constraints.outputs.pitch_limit, 4 * kDeg, 1e-15);
  EXPECT_NEAR(s.reference.depth_at(5.0), 1.75, 1e-12);
  EXPECT_EQ(s.reference.depth_at(20.0), 2.5);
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
  EXPECT_EQ(b.waves.sea.spectrum, ocean::SpectrumType::kJonswap);
  EXPECT_NEAR(b.reference.pitch, 1 * kDeg, 1e-15);
}

// PC-NMOL's disturbance model: the keys reach the observer's configuration
// (degrees for the pitch noise), the paper's controller is the default, and
// a bad value is an error naming the key.
TEST(Scenario, DisturbanceModelKeys) {
  EXPECT_EQ(Scenario{}.controller.disturbance.disturbance, DisturbanceModel::kNone);
  const Scenario s = parse_scenario(
      "controller:\n  type: pc-nmol\n  disturbance: {model: wave, frequency: 0.7, damping: 0.2, "
      "wave_noise: 0.03, pitch_noise_deg: 0.2}\n",
      "test.yaml");
  const DisturbanceObserverConfig& d = s.controller.disturbance;
  EXPECT_EQ(d.disturbance, DisturbanceModel::kWave);
  EXPECT_EQ(d.wave_frequency, 0.7);
  EXPECT_EQ(d.wave_damping, 0.2);
  EXPECT_EQ(d.wave_noise, 0.03);
  EXPECT_NEAR(d.pitch_noise, 0.2 * kDeg, 1e-15);
  for (DisturbanceModel m :
       {DisturbanceModel::kNone, DisturbanceModel::kConstant, DisturbanceModel::kWave}) {
    EXPECT_EQ(choice_name("controller.disturbance.model", m), disturbance_model_name(m));
  }
  std::string e = error_of("controller: {disturbance: {model: kalman}}");
  EXPECT_NE(e.find("controller.disturbance.model"), std::string::npos) << e;
  EXPECT_NE(e.find("'none' 'constant' 'wave'"), std::string::npos) << e;
  e = error_of("controller: {disturbance: {damping: 1.5}}");
  EXPECT_NE(e.find("controller.disturbance.damping"), std::string::npos) << e;
  e = error_of("", {parse_override("controller.disturbance.frequency=0")});
  EXPECT_NE(e.find("controller.disturbance.frequency"), std::string::npos) << e;
  e = error_of("controller: {disturbance: {modle: wave}}");
  EXPECT_NE(e.find("controller.disturbance.modle"), std::string::npos) << e;
}

TEST(Scenario, PaperPlantNeedsTheModelsSamplePeriod) {
  EXPECT_NE(error_of("controller: {period: 0.05}").find("controller.period"), std::string::npos);
}

// Every choice key is an enum once read: the names convert both ways
// through the one key table, and a bad name lists the allowed ones.
TEST(ScenarioTest, ChoicesBecomeEnumsAndBackToTheirNames) {
  const Scenario s = parse_scenario(
      "plant: {type: mujoco, integrator: rk4}\ncontroller: {type: npc, qp_solver: hildreth, "
      "linearization: quasi-lpv, prediction_model: linear}\nobserver: {type: foso, gain: paper}\n"
      "waves: {spectrum: jonswap, period_convention: mean, load_mapping: paper}\n"
      "render: {camera: below}\n",
      "e.yaml");
  EXPECT_EQ(s.plant.type, PlantType::kMujoco);
  EXPECT_EQ(s.plant.mujoco.integrator, physics::MujocoIntegrator::kRk4);
  EXPECT_EQ(s.controller.type, ControllerType::kNpc);
  EXPECT_EQ(s.controller.predictive.qp_solver, QpBackend::kHildreth);
  EXPECT_EQ(s.controller.predictive.linearization, Linearization::kQuasiLpv);
  EXPECT_EQ(s.controller.prediction_model, PredictionModel::kLinear);
  EXPECT_EQ(s.observer.type, ObserverType::kFoso);
  EXPECT_EQ(s.observer.design.gain, RosoGainChoice::kPaper);
  EXPECT_EQ(s.waves.sea.spectrum, ocean::SpectrumType::kJonswap);
  EXPECT_EQ(s.waves.sea.convention, ocean::PeriodConvention::kMean);
  EXPECT_EQ(s.waves.load_mapping, WaveLoadMapping::kPaper);
  EXPECT_EQ(s.render.camera, RenderCamera::kBelow);
  EXPECT_EQ(choice_name("controller.type", s.controller.type), "npc");
  EXPECT_EQ(choice_name("waves.spectrum", s.waves.sea.spectrum), "jonswap");
  EXPECT_EQ(choice_name("duration", 0), "");  // not a choice key
  // the controllers library names its enums as the scenario does
  for (Linearization l :
       {Linearization::kPaper, Linearization::kTaylor, Linearization::kQuasiLpv}) {
    EXPECT_EQ(choice_name("controller.linearization", l), linearization_name(l));
  }
  for (QpBackend b : {QpBackend::kActiveSet, QpBackend::kHildreth}) {
    EXPECT_EQ(choice_name("controller.qp_solver", b), qp_backend_name(b));
  }
  for (SolveStatus st : {SolveStatus::kOptimal, SolveStatus::kExternal}) {
    EXPECT_NE(std::string(solve_status_name(st)), "?");
  }
  // the resolved text reads back to the same enums
  const Scenario back = parse_scenario(scenario_to_yaml(s), "back.yaml");
  EXPECT_EQ(scenario_to_yaml(back), scenario_to_yaml(s));
  EXPECT_EQ(back.controller.predictive.linearization, Linearization::kQuasiLpv);
  try {
    parse_scenario("controller: {qp_solver: osqp}\n", "e.yaml");
    FAIL() << "no error";
  } catch (const ScenarioError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("controller.qp_solver"), std::string::npos) << m;
    EXPECT_NE(m.find("'active-set' 'hildreth'"), std::string::npos) << m;
  }
}

// plant.wave_surge_force: off by default, read as a flag, written to the
// resolved scenario, and a bad value names the key.
TEST(ScenarioTest, WaveSurgeForceIsAFlagOffByDefault) {
  EXPECT_FALSE(parse_scenario("name: a\n", "a.yaml").plant.mujoco.wave_surge_force);
  const Scenario s = parse_scenario("plant: {type: mujoco, wave_surge_force: true}\n", "b.yaml");
  EXPECT_TRUE(s.plant.mujoco.wave_surge_force);
  EXPECT_NE(scenario_to_yaml(s).find("wave_surge_force: true"), std::string::npos);
  EXPECT_TRUE(parse_scenario(scenario_to_yaml(s), "c.yaml").plant.mujoco.wave_surge_force);
  const std::string e = error_of("plant: {type: mujoco, wave_surge_force: 2}\n");
  EXPECT_NE(e.find("plant.wave_surge_force"), std::string::npos) << e;
}

// A component's default is written once, in its configuration struct; the
// scenario holds those structs, so its defaults are theirs.
TEST(ScenarioTest, DefaultsAreTheComponentsOwn) {
  const Scenario s;
  EXPECT_EQ(s.controller.predictive.horizon.horizon, HorizonSpec{}.horizon);
  EXPECT_EQ(s.controller.predictive.horizon.input_weight, HorizonSpec{}.input_weight);
  EXPECT_EQ(s.controller.predictive.hildreth_max_iterations,
            PcNmolConfig{}.hildreth_max_iterations);
  EXPECT_EQ(s.controller.npc.max_iterations, NpcConfig{}.max_iterations);
  EXPECT_EQ(s.controller.pid.depth_kp, PidConfig{}.depth_kp);
  EXPECT_EQ(s.constraints.actuator.stern_limit, ActuatorLimits{}.stern_limit);
  EXPECT_EQ(s.plant.mujoco.timestep, physics::MujocoStepSettings{}.timestep);
  EXPECT_EQ(s.perturb.drag, physics::VehiclePerturbation{}.drag);
  EXPECT_EQ(s.waves.sea.components, ocean::SeaSpec{}.components);
}

// Sweeps set drawn values on a resolved scenario directly; that must equal
// parsing the text with the same overrides.
TEST(ScenarioTest, WithOverridesEqualsParsingTheOverriddenText) {
  const Scenario base = parse_scenario("controller: {type: pid}\n", "b.yaml");
  const std::vector<Override> sets = {{"controller.type", "pc-nmol"},
                                      {"waves.encounter_angle_deg", "30"},
                                      {"reference.depth", "[[0, 1], [10, 2]]"},
                                      {"sensors.depth_noise_std", "0.02"}};
  const Scenario a = with_overrides(base, sets, "b.yaml");
  const Scenario b = parse_scenario(scenario_to_yaml(base), "b.yaml", sets);
  EXPECT_EQ(scenario_to_yaml(a), scenario_to_yaml(b));
  EXPECT_EQ(a.controller.type, ControllerType::kPcNmol);
  EXPECT_THROW(with_overrides(base, {{"controller.typo", "pid"}}, "b.yaml"), ScenarioError);
  EXPECT_THROW(
      with_overrides(base, {{"controller.period", "0.05"}, {"controller.type", "npc"}}, "b.yaml"),
      ScenarioError);  // validated like a file
}

}  // namespace
}  // namespace auvdive
