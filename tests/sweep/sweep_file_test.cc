// The sweep file, the seeds and the draws (src/sim/sweep.cc): validation
// messages, --set, the canonical form, splitmix64 and FNV-1a against their
// published vectors, the statistics of the draws, the grid layout.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <set>

#include "src/sim/sweep.h"

namespace auvdive {
namespace {

// A small sweep on the paper plant (inline base).
const char* kSweep = R"(
name: tiny
base:
  duration: 20
  plant: {type: paper}
  controller: {type: pid}
  observer: {type: truth}
runs: 4
seed: 7
parameters:
  controller.type: {grid: [pid, pc-nmol]}
  sensors.depth_noise_std: {uniform: {min: 0.0, max: 0.02}}
  vehicle.speed: {normal: {mean: 1.832, std: 0.1, clip: [1.7, 1.95]}}
  sensors.delay_steps: {choice: [0, 1, 2]}
  metrics.settling_band: 0.1
pass:
  require_status_ok: true
  max_abs_pitch_deg: 10
  max_depth_violations: 0
)";

std::string error_of(const std::string& text, const std::vector<std::string>& sets = {}) {
  try {
    parse_sweep(text, "sweeps/s.yaml", sets);
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "";
}

TEST(SweepFile, ParsesEveryPart) {
  const Sweep sw = parse_sweep(kSweep, "sweeps/tiny.yaml");
  EXPECT_EQ(sw.name, "tiny");
  EXPECT_EQ(sw.runs, 4);
  EXPECT_EQ(sw.seed, 7u);
  EXPECT_TRUE(sw.base_inline);
  ASSERT_EQ(sw.parameters.size(), 5u);
  EXPECT_EQ(sw.parameters[0].kind, SweepDistribution::kGrid);
  EXPECT_EQ(sw.parameters[1].kind, SweepDistribution::kUniform);
  EXPECT_EQ(sw.parameters[2].kind, SweepDistribution::kNormal);
  EXPECT_TRUE(sw.parameters[2].clipped);
  EXPECT_EQ(sw.parameters[3].kind, SweepDistribution::kChoice);
  EXPECT_EQ(sw.parameters[4].kind, SweepDistribution::kFixed);
  EXPECT_EQ(sw.grid_points(), 2);
  EXPECT_EQ(sw.total_runs(), 8);
  ASSERT_EQ(sw.pass.limits.size(), 2u);
  EXPECT_NEAR(sw.pass.limits[0].limit, 10 * M_PI / 180, 1e-15);
  EXPECT_EQ(sw.pass.limits[1].metric, "violations.depth");
}

TEST(SweepFile, ErrorsNameTheFileAndTheKey) {
  struct Case {
    std::string text;
    std::string expect;
  };
  const std::string base = "base: {duration: 20}\n";
  const std::vector<Case> cases = {
      {base + "runs: 2\nrunz: 3\n", "sweeps/s.yaml: runz: unknown key"},
      {base + "runs: ten\n", "sweeps/s.yaml: runs: expected an integer"},
      {base + "runs: 2.5\n", "runs: expected an integer"},
      {base + "runs: 0\n", "runs: expected an integer"},
      {"runs: 2\n", "sweeps/s.yaml: base: expected a scenario file"},
      {base + "runs: 2\nseed: -1\n", "seed: expected an integer"},
      {base + "runs: 2\nparameters:\n  perturb.mas: {uniform: {min: 1, max: 2}}\n",
       "sweeps/s.yaml: parameters.perturb.mas: unknown scenario key"},
      {base + "runs: 2\nparameters:\n  perturb.mass: {uniforn: {min: 1, max: 2}}\n",
       "parameters.perturb.mass.uniforn: unknown key"},
      {base + "runs: 2\nparameters:\n  perturb.mass: {uniform: {min: 1.1, max: 0.9}}\n",
       "parameters.perturb.mass.uniform.max: expected a number above min"},
      {base + "runs: 2\nparameters:\n  perturb.mass: {uniform: {min: a, max: 1}}\n",
       "parameters.perturb.mass.uniform.min: expected a number"},
      {base + "runs: 2\nparameters:\n  perturb.mass: {uniform: {min: 1, max: 2, mode: 1}}\n",
       "parameters.perturb.mass.uniform.mode: unknown key"},
      {base + "runs: 2\nparameters:\n  perturb.mass: {normal: {mean: 1, std: 0}}\n",
       "parameters.perturb.mass.normal.std: expected a number > 0"},
      {base +
           "runs: 2\nparameters:\n  perturb.mass: {normal: {mean: 1, std: 0.01, clip: [2, 3]}}\n",
       "parameters.perturb.mass.normal.clip: expected an interval holding"},
      {base + "runs: 2\nparameters:\n  controller.type: {grid: []}\n",
       "parameters.controller.type.grid: expected a non-empty list"},
      {base + "runs: 2\nparameters:\n  perturb.mass: [1, 2]\n",
       "parameters.perturb.mass: expected a plain value or a mapping"},
      {base + "runs: 2\npass:\n  max_pitch: 3\n", "sweeps/s.yaml: pass.max_pitch: unknown key"},
      {base + "runs: 2\npass:\n  max_abs_pitch_deg: -3\n",
       "pass.max_abs_pitch_deg: expected a number >= 0"},
      {base + "runs: 2\npass:\n  require_status_ok: maybe\n",
       "pass.require_status_ok: expected true or false"},
      {"base: {duration: -5}\nruns: 2\n", "sweeps/s.yaml: base.duration: expected a number"},
      {"base: {durashun: 5}\nruns: 2\n", "sweeps/s.yaml: base.durashun: unknown key"},
      {"base: missing.yaml\nruns: 2\n", "base: cannot open the scenario file sweeps/missing.yaml"},
      {"[1, 2]", "sweeps/s.yaml: expected a mapping of sweep keys"},
      {"runs: [1", "sweeps/s.yaml: not valid YAML"},
  };
  for (const Case& c : cases) {
    const std::string msg = error_of(c.text);
    EXPECT_NE(msg.find(c.expect), std::string::npos) << c.text << "\n=> " << msg;
  }
}

TEST(SweepFile, SetOverridesSweepAndBaseKeys) {
  const Sweep sw = parse_sweep(kSweep, "sweeps/tiny.yaml",
                               {"runs=10", "base.duration=30", "pass.max_abs_pitch_deg=8",
                                "parameters.perturb.mass={uniform: {min: 0.9, max: 1.1}}",
                                "parameters.sensors.depth_noise_std.uniform.max=0.05"});
  EXPECT_EQ(sw.runs, 10);
  EXPECT_NE(sw.base_yaml.find("duration: 30"), std::string::npos);
  EXPECT_NEAR(sw.pass.limits[0].limit, 8 * M_PI / 180, 1e-15);
  ASSERT_EQ(sw.parameters.size(), 6u);
  EXPECT_EQ(sw.parameters[5].key, "perturb.mass");
  EXPECT_EQ(sw.parameters[5].min, 0.9);
  EXPECT_EQ(sw.parameters[1].max, 0.05);
  // a --set naming an unknown key is an error like one in the file
  EXPECT_NE(error_of(kSweep, {"runz=3"}).find("runz: unknown key"), std::string::npos);
  EXPECT_NE(error_of(kSweep, {"base.durashun=3"}).find("base.durashun: unknown key"),
            std::string::npos);
  EXPECT_NE(error_of(kSweep, {"runs"}).find("expected key.path=value"), std::string::npos);
}

TEST(SweepFile, CanonicalFormReadsBackToTheSameSweep) {
  const Sweep a = parse_sweep(kSweep, "sweeps/tiny.yaml");
  const Sweep b = parse_sweep(a.canonical_yaml(), "elsewhere/sweep.yaml");
  EXPECT_EQ(a.canonical_yaml(), b.canonical_yaml());
  EXPECT_EQ(a.fingerprint(), b.fingerprint());
  // the same draws from the read-back sweep
  for (long i = 0; i < a.total_runs(); ++i) {
    const SweepRun ra = make_sweep_run(a, i), rb = make_sweep_run(b, i);
    ASSERT_EQ(ra.overrides.size(), rb.overrides.size());
    for (size_t k = 0; k < ra.overrides.size(); ++k) {
      EXPECT_EQ(ra.overrides[k].value, rb.overrides[k].value) << i << " " << ra.overrides[k].path;
    }
  }
  // more draws extend the sweep (same fingerprint); another seed does not
  EXPECT_EQ(parse_sweep(kSweep, "s.yaml", {"runs=50"}).fingerprint(), a.fingerprint());
  EXPECT_NE(parse_sweep(kSweep, "s.yaml", {"seed=8"}).fingerprint(), a.fingerprint());
  EXPECT_NE(parse_sweep(kSweep, "s.yaml", {"base.duration=21"}).fingerprint(), a.fingerprint());
  EXPECT_EQ(a.fingerprint().size(), 16u);
}

TEST(SweepSeeds, Splitmix64AndFnv1aMatchTheirReferenceVectors) {
  // splitmix64 started at 0 (Vigna's reference implementation)
  std::uint64_t state = 0;
  EXPECT_EQ(splitmix64_next(state), 0xE220A8397B1DCDAFULL);
  EXPECT_EQ(splitmix64_next(state), 0x6E789E6AA1B965F4ULL);
  EXPECT_EQ(splitmix64_next(state), 0x06C45D188009454FULL);
  // FNV-1a 64: the offset basis for "", and the published value for "a"
  EXPECT_EQ(fnv1a64(""), 0xCBF29CE484222325ULL);
  EXPECT_EQ(fnv1a64("a"), 0xAF63DC4C8601EC8CULL);
  // draw d's seed is the (d+1)-th output from the sweep seed, >> 12
  std::uint64_t s = 7;
  for (long d = 0; d < 5; ++d) EXPECT_EQ(sweep_draw_seed(7, d), splitmix64_next(s) >> 12);
  EXPECT_LT(sweep_draw_seed(7, 123456), 1ULL << 52);
}

TEST(SweepDraws, GridPointsOfADrawShareTheirDrawsAndSeeds) {
  const Sweep sw = parse_sweep(kSweep, "sweeps/tiny.yaml");
  for (long d = 0; d < sw.runs; ++d) {
    const SweepRun pid = make_sweep_run(sw, 2 * d), nmol = make_sweep_run(sw, 2 * d + 1);
    EXPECT_EQ(pid.draw, d);
    EXPECT_EQ(pid.point, 0);
    EXPECT_EQ(nmol.point, 1);
    EXPECT_EQ(pid.scenario.controller.type, ControllerType::kPid);
    EXPECT_EQ(nmol.scenario.controller.type, ControllerType::kPcNmol);
    EXPECT_EQ(pid.seed, nmol.seed);
    EXPECT_EQ(pid.scenario.seed, nmol.scenario.seed);
    EXPECT_EQ(pid.scenario.waves.sea.seed, nmol.scenario.waves.sea.seed);
    EXPECT_EQ(pid.scenario.sensors.depth_noise_std, nmol.scenario.sensors.depth_noise_std);
    EXPECT_EQ(pid.scenario.vehicle.speed, nmol.scenario.vehicle.speed);
    EXPECT_EQ(pid.scenario.metrics.settling_band, 0.1);  // the fixed value
    EXPECT_NE(static_cast<std::uint64_t>(pid.scenario.seed), pid.scenario.waves.sea.seed);
  }
  // distinct draws, distinct seeds
  EXPECT_NE(make_sweep_run(sw, 0).scenario.seed, make_sweep_run(sw, 2).scenario.seed);
  EXPECT_THROW(make_sweep_run(sw, 8), ScenarioError);
  EXPECT_THROW(make_sweep_run(sw, -1), ScenarioError);
}

TEST(SweepDraws, TheFirstGridKeyVariesSlowest) {
  const Sweep sw = parse_sweep(
      "base: {duration: 20}\nruns: 1\nparameters:\n"
      "  controller.type: {grid: [pid, pc-nmol]}\n"
      "  sensors.delay_steps: {grid: [0, 1, 2]}\n",
      "g.yaml");
  ASSERT_EQ(sw.total_runs(), 6);
  const std::vector<std::pair<std::string, int>> expect = {
      {"pid", 0}, {"pid", 1}, {"pid", 2}, {"pc-nmol", 0}, {"pc-nmol", 1}, {"pc-nmol", 2}};
  for (long i = 0; i < 6; ++i) {
    const SweepRun r = make_sweep_run(sw, i);
    EXPECT_EQ(choice_name("controller.type", r.scenario.controller.type), expect[i].first) << i;
    EXPECT_EQ(r.scenario.sensors.delay_steps, expect[i].second) << i;
  }
}

TEST(SweepDraws, DistributionsHaveTheirMomentsAndBounds) {
  const Sweep sw = parse_sweep(
      "base: {duration: 20}\nruns: 4000\nseed: 3\nparameters:\n"
      "  perturb.drag: {uniform: {min: 0.7, max: 1.3}}\n"
      "  perturb.lift: {normal: {mean: 1.0, std: 0.1}}\n"
      "  perturb.added_mass: {normal: {mean: 1.0, std: 0.1, clip: [0.95, 1.2]}}\n"
      "  sensors.delay_steps: {choice: [0, 1, 2, 3]}\n",
      "d.yaml");
  const int n = static_cast<int>(sw.total_runs());
  double sum_u = 0, sum_n = 0, sum_n2 = 0;
  double lo = 10, hi = -10, clip_lo = 10, clip_hi = -10;
  std::map<int, int> counts;
  for (long i = 0; i < n; ++i) {
    const Scenario s = make_sweep_run(sw, i).scenario;
    sum_u += s.perturb.drag;
    lo = std::min(lo, s.perturb.drag);
    hi = std::max(hi, s.perturb.drag);
    sum_n += s.perturb.lift;
    sum_n2 += s.perturb.lift * s.perturb.lift;
    clip_lo = std::min(clip_lo, s.perturb.added_mass);
    clip_hi = std::max(clip_hi, s.perturb.added_mass);
    ++counts[s.sensors.delay_steps];
  }
  // uniform on [0.7, 1.3): mean 1, std 0.6/sqrt(12); 4000 draws: se 0.0027
  EXPECT_NEAR(sum_u / n, 1.0, 4 * 0.6 / std::sqrt(12.0 * n));
  EXPECT_GE(lo, 0.7);
  EXPECT_LT(hi, 1.3);
  EXPECT_LT(lo, 0.71);
  EXPECT_GT(hi, 1.29);
  // normal: mean within 4 se, std within 5 %
  const double mean = sum_n / n, sd = std::sqrt(sum_n2 / n - mean * mean);
  EXPECT_NEAR(mean, 1.0, 4 * 0.1 / std::sqrt(n));
  EXPECT_NEAR(sd, 0.1, 0.005);
  // clipped normal: inside the clip, reaching near both ends
  EXPECT_GE(clip_lo, 0.95);
  EXPECT_LE(clip_hi, 1.2);
  EXPECT_LT(clip_lo, 0.951);
  EXPECT_GT(clip_hi, 1.18);
  // choice: each of 4 values about 1000 times (binomial sd 27)
  ASSERT_EQ(counts.size(), 4u);
  for (const auto& [v, c] : counts) EXPECT_NEAR(c, n / 4.0, 5 * 27.4) << v;
}

TEST(SweepDraws, AddingAParameterKeepsTheOthersDraws) {
  const std::string head = "base: {duration: 20}\nruns: 5\nparameters:\n";
  const Sweep a = parse_sweep(head + "  perturb.drag: {uniform: {min: 0.7, max: 1.3}}\n", "a.yaml");
  const Sweep b = parse_sweep(head +
                                  "  perturb.mass: {uniform: {min: 0.9, max: 1.1}}\n"
                                  "  perturb.drag: {uniform: {min: 0.7, max: 1.3}}\n",
                              "b.yaml");
  for (long i = 0; i < 5; ++i) {
    EXPECT_EQ(make_sweep_run(a, i).scenario.perturb.drag,
              make_sweep_run(b, i).scenario.perturb.drag);
  }
}

TEST(SweepDraws, ListedSeedsAreNotDerived) {
  const Sweep sw =
      parse_sweep("base: {duration: 20}\nruns: 3\nparameters:\n  waves.seed: 42\n", "s.yaml");
  std::set<std::int64_t> scenario_seeds;
  for (long i = 0; i < 3; ++i) {
    const SweepRun r = make_sweep_run(sw, i);
    EXPECT_EQ(r.scenario.waves.sea.seed, 42u);
    scenario_seeds.insert(r.scenario.seed);
  }
  EXPECT_EQ(scenario_seeds.size(), 3u);
}

TEST(SweepDraws, ADrawnValueTheScenarioRejectsNamesTheRunAndKey) {
  const Sweep sw = parse_sweep(
      "base: {duration: 20}\nruns: 3\nparameters:\n"
      "  sensors.delay_steps: {uniform: {min: 0, max: 3}}\n",
      "sweeps/bad.yaml");
  try {
    make_sweep_run(sw, 0);
    FAIL() << "no error";
  } catch (const ScenarioError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("sweeps/bad.yaml: run 0"), std::string::npos) << m;
    EXPECT_NE(m.find("sensors.delay_steps: expected an integer"), std::string::npos) << m;
  }
}

TEST(SweepJudge, CriteriaAgainstMetrics) {
  SweepPass pass;
  pass.limits = {{"max_abs_pitch_deg", "max_abs_pitch", 0.1, 5.7},
                 {"max_depth_violations", "violations.depth", 0, 0},
                 {"max_settling_time", "settling_time", 40, 40}};
  nlohmann::ordered_json m = {
      {"max_abs_pitch", 0.05}, {"violations", {{"depth", 0}}}, {"settling_time", 30.0}};
  EXPECT_TRUE(judge_run(pass, "ok", m).pass);
  m["max_abs_pitch"] = 0.2;
  m["violations"]["depth"] = 3;
  m["settling_time"] = nullptr;  // never settled
  const PassVerdict v = judge_run(pass, "physics failed at t = 3 s", m);
  EXPECT_FALSE(v.pass);
  EXPECT_EQ(v.failed, (std::vector<std::string>{"require_status_ok", "max_abs_pitch_deg",
                                                "max_depth_violations", "max_settling_time"}));
}

}  // namespace
}  // namespace auvdive

namespace auvdive {
namespace {

TEST(SweepSensitivity, SpearmanOnRanksWithTiesAndInfinities) {
  const std::vector<double> x{1, 2, 3, 4, 5};
  EXPECT_NEAR(spearman(x, {1, 4, 9, 16, 25}), 1.0, 1e-15);  // any increasing map
  EXPECT_NEAR(spearman(x, {5, 3, 2, 1, -7}), -1.0, 1e-15);
  // ties take their mean rank: 4 / sqrt(5 * 4)
  EXPECT_NEAR(spearman({1, 2, 3, 4}, {1, 1, 2, 2}), 4.0 / std::sqrt(20.0), 1e-15);
  // +inf ranks last: y ranks (0, 2, 1) against (0, 1, 2)
  EXPECT_NEAR(spearman({1, 2, 3}, {1, INFINITY, 2}), 0.5, 1e-15);
  EXPECT_TRUE(std::isnan(spearman(x, {2, 2, 2, 2, 2})));             // constant
  EXPECT_TRUE(std::isnan(spearman({1, 2}, {1, 2})));                 // too few
  EXPECT_NEAR(spearman({1, NAN, 2, 3}, {3, 0, 2, 1}), -1.0, 1e-15);  // NaN pairs skipped
}

}  // namespace
}  // namespace auvdive
