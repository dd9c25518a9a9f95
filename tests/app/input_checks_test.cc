// Bad input on the command line and in scenario files: exit status 2 and a
// message naming the file, line, key or option (issue 18's input checks).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "tests/app/cli_test.h"

namespace auvdive {
namespace {

using testing::read_file;
using testing::run_auvdive;
using testing::temp_dir;

// Writes `text` to dir/name and returns the path.
std::string write_text(const std::filesystem::path& dir, const std::string& name,
                       const std::string& text) {
  const auto p = dir / name;
  std::ofstream(p) << text;
  return p.string();
}

// The paper scenario by absolute path (sweep bases are relative to the sweep file).
std::string base_scenario() {
  return std::string(AUVDIVE_SOURCE_DIR) + "/scenarios/paper_depth_keeping.yaml";
}

bool has(const std::string& output, const std::string& part) {
  return output.find(part) != std::string::npos;
}

// A short paper-plant PID run: fast enough to run for real when accepted.
const char* kShortRun =
    "name: short\nduration: 1\nplant:\n  type: paper\ncontroller:\n  type: pid\n"
    "observer:\n  type: truth\n";

TEST(InputChecks, DuplicateKeysAreRejectedNamingBothLines) {
  const auto dir = temp_dir("dup");
  const std::string file = write_text(dir, "dup.yaml",
                                      "name: dup\nduration: 5\nplant:\n  type: paper\nduration: 7\n"
                                      "controller:\n  type: pid\n");
  const auto r = run_auvdive("run '" + file + "' --quiet --out '" + (dir / "out").string() + "'");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_TRUE(has(r.output, "line 5: duplicate key 'duration' (first on line 2)")) << r.output;
  EXPECT_FALSE(std::filesystem::exists(dir / "out" / "summary.json"));

  // Nested mappings too.
  const std::string nested =
      write_text(dir, "nested.yaml", "controller:\n  type: pid\n  period: 0.1\n  type: pc-nmol\n");
  const auto n = run_auvdive("run '" + nested + "' --quiet --out '" + (dir / "o2").string() + "'");
  EXPECT_EQ(n.status, 2) << n.output;
  EXPECT_TRUE(has(n.output, "line 4: duplicate key 'type' (first on line 2)")) << n.output;

  // A --set of the duplicated key does not hide the duplicate.
  const auto s = run_auvdive("run '" + file + "' --quiet --set duration=3 --out '" +
                             (dir / "o3").string() + "'");
  EXPECT_EQ(s.status, 2) << s.output;
  EXPECT_TRUE(has(s.output, "duplicate key 'duration'")) << s.output;
}

TEST(InputChecks, DuplicateKeysInASweepFileAreRejected) {
  const auto dir = temp_dir("dupsweep");
  const std::string file =
      write_text(dir, "sweep.yaml", "name: s\nbase: " + base_scenario() + "\nruns: 2\nruns: 3\n");
  const auto r = run_auvdive("sweep '" + file + "' --quiet --out '" + (dir / "out").string() + "'");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_TRUE(has(r.output, "line 4: duplicate key 'runs' (first on line 3)")) << r.output;
}

TEST(InputChecks, AnUnterminatedQuoteAtTheEndIsRejected) {
  const auto dir = temp_dir("quote");
  const std::string file = write_text(dir, "q.yaml",
                                      "duration: 1\nname: \"short\nplant:\n  type: paper\n"
                                      "controller:\n  type: pid\n");
  const auto r = run_auvdive("run '" + file + "' --quiet --out '" + (dir / "out").string() + "'");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_TRUE(has(r.output, "line 2: the quoted string opened here runs on over line 3"))
      << r.output;
  EXPECT_TRUE(has(r.output, "closing quote missing")) << r.output;

  // A quoted string that is closed is fine, over lines or not.
  const std::string ok = write_text(dir, "ok.yaml",
                                    "name: 'short'\nduration: 1\nplant:\n  type: paper\n"
                                    "controller:\n  type: pid\nobserver:\n  type: truth\n");
  const auto g = run_auvdive("run '" + ok + "' --quiet --out '" + (dir / "ok").string() + "'");
  EXPECT_EQ(g.status, 0) << g.output;
}

TEST(InputChecks, NonScalarKeysAndDeepNestingAreNamed) {
  const auto dir = temp_dir("keys");
  const std::string file = write_text(dir, "k.yaml", "duration: 1\n[a, b]: 3\n");
  const auto r = run_auvdive("run '" + file + "' --quiet --out '" + (dir / "out").string() + "'");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_TRUE(has(r.output, "line 2: a key must be a plain name, got a list")) << r.output;

  std::string deep = "duration: ";
  for (int i = 0; i < 5000; ++i) deep += "[";
  const std::string d = write_text(dir, "deep.yaml", deep + "\n");
  const auto e = run_auvdive("run '" + d + "' --quiet --out '" + (dir / "o2").string() + "'");
  EXPECT_EQ(e.status, 2) << e.output;
  EXPECT_TRUE(has(e.output, "nested deeper than 64 levels") || has(e.output, "nested too deeply"))
      << e.output;
  EXPECT_FALSE(has(e.output, "bad file")) << e.output;
}

TEST(InputChecks, BadSetValuesAreBlamedOnTheOption) {
  const auto dir = temp_dir("setmsg");
  const std::string file = write_text(dir, "s.yaml", kShortRun);
  const auto r = run_auvdive("run '" + file + "' --quiet --set controller.horizon=abc --out '" +
                             (dir / "out").string() + "'");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_TRUE(has(r.output, "--set controller.horizon=abc: controller.horizon: expected"))
      << r.output;
  EXPECT_FALSE(has(r.output, "(line 1)")) << r.output;
}

TEST(InputChecks, MalformedAndGroupSetPathsSayWhatIsWrong) {
  for (const char* path : {".duration", "duration.", "controller..type"}) {
    const auto r = run_auvdive(
        std::string("run scenarios/paper_depth_keeping.yaml --quiet --set ") + path + "=1");
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_TRUE(has(r.output, "malformed key path")) << path << ": " << r.output;
    EXPECT_FALSE(has(r.output, "expected one of: \n")) << r.output;
  }
  const auto g =
      run_auvdive("run scenarios/paper_depth_keeping.yaml --quiet --set controller.pid=1");
  EXPECT_EQ(g.status, 2) << g.output;
  EXPECT_TRUE(has(g.output, "controller.pid is a group of keys")) << g.output;
  EXPECT_TRUE(has(g.output, "depth_kp")) << g.output;

  const auto u = run_auvdive("run scenarios/paper_depth_keeping.yaml --quiet --set nosuch.key=1");
  EXPECT_EQ(u.status, 2) << u.output;
  EXPECT_TRUE(has(u.output, "unknown key 'nosuch' in the top level; expected one of: "))
      << u.output;
  EXPECT_TRUE(has(u.output, "controller")) << u.output;
}

TEST(InputChecks, AnUnknownSubcommandListsTheSubcommands) {
  const auto r = run_auvdive("frobnicate");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_TRUE(has(r.output, "unknown subcommand 'frobnicate'")) << r.output;
  for (const char* sub : {"run", "sweep", "merge", "waves", "render", "compare", "identify"}) {
    EXPECT_TRUE(has(r.output, sub)) << sub << ": " << r.output;
  }
  const auto none = run_auvdive("");
  EXPECT_EQ(none.status, 2) << none.output;
  EXPECT_TRUE(has(none.output, "a subcommand is required; expected one of: ")) << none.output;
}

TEST(InputChecks, RenderSizeWithAZeroSideAndAnOverflowingShardAreRejected) {
  const auto dir = temp_dir("sizes");
  for (const char* size : {"0x0", "16x0", "0x16"}) {
    const auto r = run_auvdive("render '" + dir.string() + "' --size " + size);
    EXPECT_EQ(r.status, 2) << size << ": " << r.output;
    EXPECT_TRUE(has(r.output, "--size")) << r.output;
  }
  const std::string sweep =
      write_text(dir, "sweep.yaml",
                 "name: s\nbase: " + base_scenario() +
                     "\nruns: 1\nparameters:\n  controller.type: {grid: [pid]}\n");
  for (const char* shard : {"1/99999999999", "99999999999/99999999999", "1/2x", "/2"}) {
    const auto r = run_auvdive("sweep '" + sweep + "' --quiet --shard " + shard + " --out '" +
                               (dir / "out").string() + "'");
    EXPECT_EQ(r.status, 2) << shard << ": " << r.output;
    EXPECT_TRUE(has(r.output, std::string("--shard ") + shard + ": expected I/N")) << r.output;
  }
}

TEST(InputChecks, RunsThatWouldTakeTooManyPhysicsStepsAreRefused) {
  const auto dir = temp_dir("steps");
  const std::string file =
      write_text(dir, "m.yaml", "name: m\nduration: 10\nplant:\n  type: mujoco\n");
  const auto r = run_auvdive("run '" + file +
                             "' --quiet --set duration=1000000 --set plant.timestep=0.00001 "
                             "--out '" +
                             (dir / "out").string() + "'");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_TRUE(has(r.output, "plant.timestep")) << r.output;
  EXPECT_TRUE(has(r.output, "plant.max_steps")) << r.output;
  // The bound is a key, and counts the paper plant's steps (one per period).
  const auto p =
      run_auvdive("run '" + write_text(dir, "p.yaml", kShortRun) +
                  "' --quiet --set plant.max_steps=5 --out '" + (dir / "p").string() + "'");
  EXPECT_EQ(p.status, 2) << p.output;
  EXPECT_TRUE(has(p.output, "10 physics steps, more than plant.max_steps = 5")) << p.output;
}

TEST(InputChecks, IdentifyRejectsANanSpeed) {
  const auto r = run_auvdive("identify models/dolphin_mk2.xml --speed nan");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_TRUE(has(r.output, "--speed nan: expected a finite number")) << r.output;
}

TEST(InputChecks, CompareOnASummaryOfTheWrongShapeNamesTheFile) {
  const auto dir = temp_dir("cmpshape");
  const auto run = dir / "run";
  const auto r0 = run_auvdive("run '" + write_text(dir, "s.yaml", kShortRun) + "' --quiet --out '" +
                              run.string() + "'");
  ASSERT_EQ(r0.status, 0) << r0.output;
  for (const char* summary : {"[1, 2, 3]", "{\"controller\": 3}", "{\"depth_iae\": \"big\"}"}) {
    std::ofstream(run / "summary.json") << summary;
    const auto r =
        run_auvdive("compare '" + run.string() + "' --out '" + (dir / "cmp").string() + "'");
    EXPECT_EQ(r.status, 2) << summary << ": " << r.output;
    EXPECT_TRUE(has(r.output, (run / "summary.json").string() + ": ")) << r.output;
    EXPECT_FALSE(has(r.output, "type_error")) << r.output;
  }
}

TEST(InputChecks, AnInfeasibleLipschitzConstantIsAnInputErrorNamingTheLimit) {
  const auto dir = temp_dir("lipschitz");
  const std::string file =
      write_text(dir, "l.yaml",
                 "name: l\nduration: 1\nplant:\n  type: paper\ncontroller:\n  type: pid\n"
                 "observer:\n  type: roso\n  lipschitz: 1\n");
  const auto r = run_auvdive("run '" + file + "' --quiet --out '" + (dir / "out").string() + "'");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_TRUE(has(r.output, file + ": observer.lipschitz = 1: ")) << r.output;
  EXPECT_TRUE(has(r.output, "feasible up to observer.lipschitz = 0.1019")) << r.output;
}

TEST(InputChecks, WavesRefusesARecordThatCannotFit) {
  const auto dir = temp_dir("wavesize");
  const auto r = run_auvdive("waves scenarios/paper_depth_keeping.yaml --duration 1e12 --out '" +
                             dir.string() + "'");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_TRUE(has(r.output, "--duration 1e+12 s would need")) << r.output;
  EXPECT_TRUE(has(r.output, "GB of memory")) << r.output;
}

}  // namespace
}  // namespace auvdive
