// The sweep and a 6-DOF plant's metrics: pass criteria on roll, heading
// and rudder (in degrees in the file, radians in the metrics), absent
// metrics of a plant without those columns, the summary.csv columns, and
// plant.model drawn from a list of MJCF files with a clear error for a bad
// list.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "src/sim/sweep.h"

namespace auvdive {
namespace {

namespace fs = std::filesystem;
using nlohmann::ordered_json;

const std::string kModels = std::string(AUVDIVE_SOURCE_DIR) + "/models";

std::string error_of(const std::string& text) {
  try {
    parse_sweep(text, kModels + "/s.yaml");
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "";
}

// Every roll criterion is known, its limit in radians: 3 deg = pi / 60.
TEST(RollSweep, PassCriteriaOnRollHeadingAndRudderTakeDegrees) {
  const Sweep sw = parse_sweep(R"(
base: {duration: 20}
runs: 1
pass:
  max_abs_roll_deg: 3
  max_roll_rms_deg: 1.5
  max_heading_rmse_deg: 2
  max_abs_rudder_deg: 30
  max_abs_rudder_rate_deg_s: 5
)",
                               "sweeps/s.yaml");
  const std::map<std::string, std::pair<std::string, double>> expect = {
      {"max_abs_roll_deg", {"max_abs_roll", 3.0}},
      {"max_roll_rms_deg", {"roll_rms", 1.5}},
      {"max_heading_rmse_deg", {"heading_rmse", 2.0}},
      {"max_abs_rudder_deg", {"max_abs_rudder", 30.0}},
      {"max_abs_rudder_rate_deg_s", {"max_abs_rudder_rate", 5.0}}};
  ASSERT_EQ(sw.pass.limits.size(), expect.size());
  for (const PassLimit& l : sw.pass.limits) {
    ASSERT_TRUE(expect.count(l.criterion)) << l.criterion;
    EXPECT_EQ(l.metric, expect.at(l.criterion).first);
    EXPECT_NEAR(l.limit, expect.at(l.criterion).second * M_PI / 180, 1e-15) << l.criterion;
  }
}

// A roll beyond the limit fails, within it passes; null (a run too short
// for the settled window, or a blow-up) fails like any null metric; a
// plant without a roll column (no key at all) cannot roll and passes.
TEST(RollSweep, RollCriteriaJudgeTheValueAndLetAPlantWithoutRollPass) {
  SweepPass pass;
  pass.limits = {{"max_abs_roll_deg", "max_abs_roll", 3 * M_PI / 180, 3},
                 {"max_roll_rms_deg", "roll_rms", 1 * M_PI / 180, 1}};
  ordered_json m = {{"depth_iae", 1.0}};
  EXPECT_TRUE(judge_run(pass, "ok", m).pass);  // the vertical-plane plant
  m["max_abs_roll"] = 2.9 * M_PI / 180;
  m["roll_rms"] = 0.5 * M_PI / 180;
  EXPECT_TRUE(judge_run(pass, "ok", m).pass);
  m["max_abs_roll"] = 3.1 * M_PI / 180;
  EXPECT_EQ(judge_run(pass, "ok", m).failed, std::vector<std::string>{"max_abs_roll_deg"});
  m["max_abs_roll"] = 2.0 * M_PI / 180;
  m["roll_rms"] = nullptr;
  EXPECT_EQ(judge_run(pass, "ok", m).failed, std::vector<std::string>{"max_roll_rms_deg"});
  // a criterion on a metric every run has still fails when it is missing
  pass.limits = {{"max_abs_pitch_deg", "max_abs_pitch", 0.1, 5.7}};
  EXPECT_FALSE(judge_run(pass, "ok", m).pass);
}

// A list of models: each of two files is drawn (30 draws, p = 1/2 each:
// both missing with probability 2^-29), the run's scenario names the model
// drawn, and both files' content is recorded as an input of the sweep.
TEST(RollSweep, PlantModelIsDrawnFromAListOfMjcfFiles) {
  const fs::path dir = fs::temp_directory_path() / "auvdive_roll_sweep";
  fs::remove_all(dir);
  fs::create_directories(dir);
  fs::copy_file(kModels + "/dolphin_mk2.xml", dir / "a.xml");
  fs::copy_file(kModels + "/dolphin_mk2.xml", dir / "b.xml");
  std::ofstream(dir / "b.xml", std::ios::app) << "<!-- b -->\n";
  const std::string text = R"(
base:
  duration: 2
  plant: {type: mujoco, model: a.xml}
runs: 30
seed: 11
parameters:
  plant.model: {choice: [a.xml, b.xml]}
)";
  const Sweep sw = parse_sweep(text, (dir / "s.yaml").string());
  EXPECT_TRUE(sw.inputs.count("a.xml"));
  EXPECT_TRUE(sw.inputs.count("b.xml"));
  EXPECT_NE(sw.inputs.at("a.xml"), sw.inputs.at("b.xml"));
  std::set<std::string> drawn;
  for (long i = 0; i < sw.total_runs(); ++i) {
    const SweepRun r = make_sweep_run(sw, i);
    const std::string file = fs::path(r.scenario.model_path()).filename().string();
    drawn.insert(file);
    bool listed = false;
    for (const Override& o : r.overrides)
      listed = listed || (o.path == "plant.model" && o.value == file);
    EXPECT_TRUE(listed) << i;
  }
  EXPECT_EQ(drawn, (std::set<std::string>{"a.xml", "b.xml"}));
}

// A bad list is refused when the sweep is read, naming the file, the key,
// the entry and the value, even for a value no run would draw (one run).
TEST(RollSweep, ABadModelListNamesTheEntry) {
  const std::string head =
      "base:\n  duration: 2\n  plant: {type: mujoco, model: dolphin_mk2.xml}\n"
      "runs: 1\nparameters:\n  plant.model: ";
  EXPECT_EQ(error_of(head + "{choice: [dolphin_mk2.xml, nope.xml]}\n"),
            kModels + "/s.yaml: parameters.plant.model.choice[1]: nope.xml: no such MJCF file " +
                "(looked for in " + kModels + ", the directory above it and the working " +
                "directory)");
  EXPECT_NE(error_of(head + "{grid: [nope.xml]}\n")
                .find("s.yaml: parameters.plant.model.grid[0]: nope.xml: no such MJCF file"),
            std::string::npos);
  EXPECT_NE(error_of(head + "{choice: [3, dolphin_mk2.xml]}\n")
                .find("parameters.plant.model.choice[0]: 3: no such MJCF file"),
            std::string::npos);
  EXPECT_NE(error_of(head + "{uniform: {min: 0, max: 1}}\n")
                .find("parameters.plant.model: expected an MJCF file or a {choice: [...]} or "
                      "{grid: [...]} of MJCF files, got a uniform distribution"),
            std::string::npos);
  EXPECT_EQ(error_of(head + "{choice: [dolphin_mk2.xml]}\n"), "");
  // a sweep file named without a directory: relative to the working one
  try {
    parse_sweep(head + "{choice: [nope.xml]}\n", "s.yaml");
    ADD_FAILURE() << "no throw";
  } catch (const ScenarioError& e) {
    EXPECT_STREQ(e.what(),
                 "s.yaml: parameters.plant.model.choice[0]: nope.xml: no such MJCF file (looked "
                 "for in the working directory)");
  }
}

// summary.csv has the roll columns only when a record has them: a sweep of
// the vertical-plane plants keeps its columns.
TEST(RollSweep, SummaryCsvHasRollColumnsOnlyWhenARunHasThem) {
  const Sweep sw = parse_sweep("base: {duration: 20}\nruns: 2\n", "sweeps/s.yaml");
  auto record = [](long index, bool roll) {
    ordered_json r = {{"index", index},
                      {"draw", index},
                      {"point", 0},
                      {"seed", 1},
                      {"status", "ok"},
                      {"pass", true},
                      {"failed", ordered_json::array()},
                      {"controller", "pid"}};
    r["metrics"] = {{"depth_iae", 1.5}};
    if (roll) r["metrics"]["max_abs_roll"] = 0.05;
    return r;
  };
  auto header_of = [&](const SweepRecords& recs, const std::string& name) {
    const fs::path dir = fs::temp_directory_path() / "auvdive_roll_sweep_csv" / name;
    fs::remove_all(dir);
    fs::create_directories(dir);
    std::string err;
    write_sweep_results(sw, recs, dir.string(), SweepInvocation{}, &err);
    std::ifstream in(dir / "summary.csv");
    std::string header, row0, row1;
    std::getline(in, header);
    std::getline(in, row0);
    std::getline(in, row1);
    return std::vector<std::string>{header, row0, row1};
  };
  const auto plain = header_of({{0, record(0, false)}, {1, record(1, false)}}, "plain");
  for (const char* key : {"max_abs_roll", "roll_rms", "heading_rmse", "rudder"}) {
    EXPECT_EQ(plain[0].find(key), std::string::npos) << key << " in " << plain[0];
  }
  const auto rolled = header_of({{0, record(0, false)}, {1, record(1, true)}}, "rolled");
  ASSERT_NE(rolled[0].find(",max_abs_roll,"), std::string::npos) << rolled[0];
  // every other column as before, in order
  std::string without = rolled[0];
  without.erase(without.find(",max_abs_roll"), std::string(",max_abs_roll").size());
  EXPECT_EQ(without, plain[0]);
  EXPECT_NE(rolled[2].find(",0.05,"), std::string::npos) << rolled[2];
}

}  // namespace
}  // namespace auvdive
