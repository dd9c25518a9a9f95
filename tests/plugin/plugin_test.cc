// Controller plugins (controllers/controller_plugin.h) end to end: the
// example C plugin flying the paper plant, its equivalence with the
// built-in PID, every way a plugin can fail (exit 2 before the run, exit 1
// with the status in summary.json), sweeps with several threads, and the
// controller.plugin.* keys.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>

#include "src/sim/closed_loop.h"
#include "src/sim/csv_table.h"
#include "src/sim/run_model.h"
#include "src/sim/scenario.h"
#include "tests/app/cli_test.h"

namespace auvdive {
namespace {

namespace fs = std::filesystem;
using testing::read_file;
using testing::run_auvdive;
using testing::temp_dir;

const std::string kScenario = "scenarios/plugin_pd.yaml";

// A plugin module built by examples/plugins/CMakeLists.txt.
std::string plugin(const std::string& name) {
  return (fs::path(AUVDIVE_BINARY).parent_path() / "examples" / "plugins" /
          ("libauvdive_" + name + ".so"))
      .string();
}

std::string quoted(const std::string& s) {
  return "'" + s + "'";
}

// `auvdive run` of the plugin scenario with the library `lib`, extra
// --set options and the output in `dir`.
testing::CommandResult run_plugin(const std::string& lib, const std::string& sets,
                                  const fs::path& dir) {
  return run_auvdive("run " + kScenario + " --quiet --set " +
                     quoted("controller.plugin.path=" + lib) + " " + sets + " --out " +
                     quoted(dir.string()));
}

nlohmann::json summary(const fs::path& dir) {
  return nlohmann::json::parse(read_file(dir / "summary.json"));
}

TEST(PluginRun, TheCPdPluginSettlesThePaperPlant) {
  const auto d = temp_dir("plugin-pd");
  const auto r = run_plugin(plugin("pd"), "", d);
  ASSERT_EQ(r.status, 0) << r.output;
  const CsvTable log = read_csv((d / "log.csv").string());
  ASSERT_EQ(log.rows(), 1001u);  // 100 s at 0.1 s
  const auto& t = log.at("t");
  const auto& depth = log.at("depth");
  double worst = 0;
  for (size_t i = 0; i < log.rows(); ++i) {
    if (t[i] >= 40.0 - 1e-9) worst = std::max(worst, std::abs(depth[i] - 3.5));
  }
  EXPECT_LT(worst, 0.05) << "largest depth error after 40 s";
  // it does dive (not a controller that never moves)
  EXPECT_GT(depth[400], 3.0);
  const auto s = summary(d);
  EXPECT_EQ(s["status"], "ok");
  EXPECT_EQ(s["controller"], "plugin");
  EXPECT_EQ(s["constraint_violations"], 0);
  // the resolved scenario names the library by its full path and keeps the
  // configuration, and runs again as is
  const Scenario again = load_scenario((d / "scenario.yaml").string());
  EXPECT_EQ(again.controller.type, ControllerType::kPlugin);
  EXPECT_TRUE(fs::path(again.controller.plugin.path).is_absolute());
  EXPECT_EQ(
      nlohmann::json::parse(again.controller.plugin.config),
      nlohmann::json::parse(R"({"depth_kp":0.2,"depth_kd":0.4,"pitch_kp":0.5,"pitch_kd":1.2})"));
  fs::remove_all(d);
}

// A second method: the C plugin with the built-in PID's integral gain is
// the same control law as controller.type pid, so the two runs command the
// same deflections (up to rounding).
TEST(PluginRun, WithTheIntegralTheCPluginIsTheBuiltInPid) {
  const auto a = temp_dir("plugin-as-pid"), b = temp_dir("builtin-pid");
  const auto ra =
      run_plugin(plugin("pd"), "--set " + quoted("controller.plugin.config={depth_ki: 0.002}"), a);
  ASSERT_EQ(ra.status, 0) << ra.output;
  const auto rb = run_auvdive("run " + kScenario + " --quiet --set controller.type=pid --out " +
                              quoted(b.string()));
  ASSERT_EQ(rb.status, 0) << rb.output;
  const CsvTable la = read_csv((a / "log.csv").string()), lb = read_csv((b / "log.csv").string());
  ASSERT_EQ(la.rows(), lb.rows());
  double largest = 0;
  for (const char* c : {"bow_cmd", "stern_cmd", "depth"}) {
    for (size_t i = 0; i < la.rows(); ++i) {
      largest = std::max(largest, std::abs(la.at(c)[i] - lb.at(c)[i]));
    }
  }
  EXPECT_LT(largest, 1e-9);
  // and they differ from the PD without the integral: the comparison sees the gain
  const auto pd = temp_dir("plugin-pd-only");
  ASSERT_EQ(run_plugin(plugin("pd"), "", pd).status, 0);
  const CsvTable lp = read_csv((pd / "log.csv").string());
  double diff = 0;
  for (size_t i = 0; i < lp.rows(); ++i) {
    diff = std::max(diff, std::abs(lp.at("bow_cmd")[i] - la.at("bow_cmd")[i]));
  }
  EXPECT_GT(diff, 1e-6);
  for (const auto& d : {a, b, pd}) fs::remove_all(d);
}

// Input errors: exit 2 before the run, naming the key and the library.
TEST(PluginErrors, AMissingFileIsAnInputError) {
  const auto d = temp_dir("plugin-missing");
  const std::string lib = (d / "no_such_plugin.so").string();
  const auto r = run_plugin(lib, "", d / "out");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("controller.plugin.path: " + lib + ": no such file"), std::string::npos)
      << r.output;
  EXPECT_FALSE(fs::exists(d / "out" / "log.csv"));
  fs::remove_all(d);
}

TEST(PluginErrors, AFileThatIsNotALibraryIsAnInputError) {
  const auto d = temp_dir("plugin-notlib");
  const std::string lib = (d / "text.so").string();
  std::ofstream(lib) << "not a shared library\n";
  const auto r = run_plugin(lib, "", d / "out");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("controller.plugin.path: " + lib + ": cannot load the library"),
            std::string::npos)
      << r.output;
  fs::remove_all(d);
}

TEST(PluginErrors, AMissingFunctionIsAnInputError) {
  const auto d = temp_dir("plugin-nosym");
  const auto r = run_plugin(plugin("test_no_destroy"), "", d);
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("controller.plugin.path: " + plugin("test_no_destroy") +
                          ": the library does not export auvdive_controller_destroy"),
            std::string::npos)
      << r.output;
  fs::remove_all(d);
}

TEST(PluginErrors, AnotherAbiVersionIsAnInputError) {
  const auto d = temp_dir("plugin-abi");
  const auto r = run_plugin(plugin("test_wrong_abi"), "", d);
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("controller.plugin.path: " + plugin("test_wrong_abi") +
                          ": plugin ABI version 2; this auvdive loads version 1"),
            std::string::npos)
      << r.output;
  fs::remove_all(d);
}

TEST(PluginErrors, AFailedCreateIsAnInputErrorWithItsReason) {
  const auto d = temp_dir("plugin-create") / "out";
  const auto r = run_plugin(plugin("test_failing"),
                            "--set " + quoted("controller.plugin.config={fail_create: 1}"), d);
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("controller.plugin.path: " + plugin("test_failing") +
                          ": the plugin's create failed: fail_create is set: refusing to start"),
            std::string::npos)
      << r.output;
  EXPECT_FALSE(fs::exists(d / "log.csv"));  // before the run
  fs::remove_all(d.parent_path());
}

TEST(PluginErrors, AConfigurationOfThePdPluginIsChecked) {
  const auto d = temp_dir("plugin-badkey");
  const auto r =
      run_plugin(plugin("pd"), "--set " + quoted("controller.plugin.config={depth_kq: 1}"), d);
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("create failed: unknown key 'depth_kq'"), std::string::npos) << r.output;
  fs::remove_all(d);
}

// Run-time failures: exit 1, the status in summary.json, the log up to there.
void expect_stopped_at(const fs::path& d, const std::string& status_part, double t_stop) {
  const auto s = summary(d);
  const std::string status = s["status"];
  EXPECT_NE(status.find(status_part), std::string::npos) << status;
  const CsvTable log = read_csv((d / "log.csv").string());
  ASSERT_GT(log.rows(), 0u);
  EXPECT_NEAR(log.at("t").back(), t_stop, 1e-9);
}

TEST(PluginFailures, ANonzeroStatusStopsTheRunWithThePluginsMessage) {
  const auto d = temp_dir("plugin-status");
  const auto r = run_plugin(plugin("test_failing"),
                            "--set " + quoted("controller.plugin.config={status_at: 2}"), d);
  EXPECT_EQ(r.status, 1) << r.output;
  expect_stopped_at(
      d,
      "controller failed: plugin " + plugin("test_failing") +
          " returned status 7: the test plugin fails at t = 2 s on purpose at t = 2 s",
      2.0);
  fs::remove_all(d);
}

TEST(PluginFailures, ANanCommandStopsTheRun) {
  const auto d = temp_dir("plugin-nan");
  const auto r = run_plugin(plugin("test_failing"),
                            "--set " + quoted("controller.plugin.config={nan_at: 3}"), d);
  EXPECT_EQ(r.status, 1) << r.output;
  expect_stopped_at(d, "the controller returned a non-finite elevator command at t = 3 s", 3.0);
  // the plugin's iteration count is logged
  EXPECT_EQ(read_csv((d / "log.csv").string()).at("qp_iterations").front(), 3.0);
  fs::remove_all(d);
}

TEST(PluginFailures, AnExceptionOfACppPluginIsCaughtAtTheBoundary) {
  const auto d = temp_dir("plugin-throw");
  const auto r = run_plugin(plugin("test_throwing"), "", d);
  EXPECT_EQ(r.status, 1) << r.output;
  expect_stopped_at(d, "threw: the C++ test plugin throws on purpose at t = 1 s", 1.0);
  fs::remove_all(d);
}

// runs.jsonl as index -> line, whatever the order of the lines.
std::map<long, std::string> lines_by_index(const fs::path& file) {
  std::map<long, std::string> out;
  std::istringstream in(read_file(file));
  for (std::string line; std::getline(in, line);) {
    const auto j = nlohmann::json::parse(line);
    out.emplace(j["index"].get<long>(), line);
  }
  return out;
}

// One plugin instance per run: runs on two threads are the runs on one.
TEST(PluginSweep, TwoThreadsGiveTheSameRunsAsOne) {
  const auto d = temp_dir("plugin-sweep");
  const fs::path sweep = d / "sweep.yaml";
  std::ofstream(sweep) << "name: plugin_sweep\n"
                       << "base: " << (fs::path(AUVDIVE_SOURCE_DIR) / kScenario).string() << "\n"
                       << "runs: 4\nseed: 5\nparameters:\n"
                       << "  duration: 20\n  metrics.steady_start: 10\n"
                       << "  controller.plugin.path: " << plugin("pd") << "\n"
                       << "  sensors.depth_noise_std: {uniform: {min: 0.0, max: 0.02}}\n"
                       << "  waves.spectrum: pierson-moskowitz\n"
                       << "  waves.load_scale: {uniform: {min: 0.0, max: 0.05}}\n";
  const auto r1 = run_auvdive("sweep " + quoted(sweep.string()) + " --quiet --jobs 1 --out " +
                              quoted((d / "one").string()));
  ASSERT_EQ(r1.status, 0) << r1.output;
  const auto r2 = run_auvdive("sweep " + quoted(sweep.string()) + " --quiet --jobs 2 --out " +
                              quoted((d / "two").string()));
  ASSERT_EQ(r2.status, 0) << r2.output;
  const auto one = lines_by_index(d / "one" / "runs.jsonl");
  EXPECT_EQ(one.size(), 4u);
  EXPECT_EQ(one, lines_by_index(d / "two" / "runs.jsonl"));
  // the draws differ, so equal files are not equal by accident
  EXPECT_NE(nlohmann::json::parse(one.at(0))["metrics"],
            nlohmann::json::parse(one.at(1))["metrics"]);
  fs::remove_all(d);
}

// reset() gives a fresh instance: a second episode of the same loop (the
// plugin's depth integral would carry over otherwise) repeats the first.
TEST(PluginLoop, ResetStartsTheSameEpisodeAgain) {
  const Scenario s = load_scenario(
      std::string(AUVDIVE_SOURCE_DIR) + "/" + kScenario,
      {parse_override("controller.plugin.path=" + plugin("pd")), parse_override("duration=20"),
       parse_override("controller.plugin.config.depth_ki=0.05")});
  const RunModel model = build_run_model(s);
  ClosedLoop loop(model);
  auto episode = [&] {
    loop.reset();
    while (loop.step()) {
    }
    EXPECT_TRUE(loop.ok()) << loop.status();
    return loop.take_rows();
  };
  const auto first = episode();
  const auto second = episode();
  ASSERT_EQ(first.size(), 201u);
  ASSERT_EQ(second.size(), first.size());
  for (size_t k = 0; k < first.size(); ++k) {
    ASSERT_EQ(first[k].u_cmd, second[k].u_cmd) << "sample " << k;
  }
  // the integral is there to be carried: the last command is not the first
  EXPECT_NE(first.back().u_cmd, first.front().u_cmd);
}

// The keys.
TEST(PluginScenario, TheConfigurationIsAnyMappingAsJson) {
  const Scenario s = parse_scenario(
      "controller:\n  type: plugin\n  plugin:\n    path: lib.so\n"
      "    config: {gain: 0.5, name: 'x', quoted: '3', list: [1, 2], nested: {on: true}}\n",
      "test.yaml");
  EXPECT_EQ(nlohmann::json::parse(s.controller.plugin.config),
            nlohmann::json::parse(
                R"({"gain":0.5,"name":"x","quoted":"3","list":[1.0,2.0],"nested":{"on":true}})"));
  // written back and read again unchanged
  const Scenario again = parse_scenario(scenario_to_yaml(s), "resolved.yaml");
  EXPECT_EQ(again.controller.plugin.config, s.controller.plugin.config);
  EXPECT_EQ(again.controller.plugin.path, "lib.so");
}

TEST(PluginScenario, OverridesSetKeysInsideTheConfiguration) {
  const std::string yaml =
      "controller:\n  type: plugin\n  plugin:\n    path: lib.so\n"
      "    config: {gain: 0.5, inner: {a: 1}}\n";
  const nlohmann::json expected =
      nlohmann::json::parse(R"({"gain":2.0,"inner":{"a":1.0,"b":"x"}})");
  const Scenario s = parse_scenario(yaml, "test.yaml",
                                    {parse_override("controller.plugin.config.gain=2"),
                                     parse_override("controller.plugin.config.inner.b=x")});
  EXPECT_EQ(nlohmann::json::parse(s.controller.plugin.config), expected);
  // the same without YAML text (as sweeps apply their draws)
  const Scenario base = parse_scenario(yaml, "test.yaml");
  const Scenario t = with_overrides(base,
                                    {parse_override("controller.plugin.config.gain=2"),
                                     parse_override("controller.plugin.config.inner.b=x")},
                                    "sweep.yaml");
  EXPECT_EQ(nlohmann::json::parse(t.controller.plugin.config), expected);
  EXPECT_THROW(with_overrides(base, {parse_override("controller.plugin.config.gain.x=1")}, "s"),
               ScenarioError);
}

TEST(PluginScenario, BadKeysAreNamed) {
  try {
    parse_scenario("controller:\n  type: plugin\n", "test.yaml");
    FAIL() << "no error for a plugin without a path";
  } catch (const ScenarioError& e) {
    EXPECT_NE(std::string(e.what()).find("controller.plugin.path"), std::string::npos) << e.what();
  }
  try {
    parse_scenario("controller:\n  plugin:\n    config: 3\n", "test.yaml");
    FAIL() << "no error for a configuration that is not a mapping";
  } catch (const ScenarioError& e) {
    EXPECT_NE(std::string(e.what()).find("controller.plugin.config"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace auvdive
