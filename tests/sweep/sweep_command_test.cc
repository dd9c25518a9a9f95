// End-to-end tests of `auvdive sweep` and `auvdive merge` on the paper
// plant: the files, shards, resuming, thread counts, merging, reproducing
// one run, and the exit status of bad input.
#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>

#include "tests/app/cli_test.h"

namespace auvdive {
namespace {

namespace fs = std::filesystem;
using testing::read_file;
using testing::run_auvdive;
using testing::temp_dir;

const std::string kSweep = "tests/sweep/paper_sweep.yaml";  // 2 controllers x 3 draws

std::string quoted(const fs::path& p) {
  return "'" + p.string() + "'";
}

// runs.jsonl as index -> line, whatever the order of the lines.
std::map<long, std::string> lines_by_index(const fs::path& file) {
  std::map<long, std::string> out;
  std::istringstream in(read_file(file));
  for (std::string line; std::getline(in, line);) {
    const auto j = nlohmann::json::parse(line);
    EXPECT_TRUE(out.emplace(j["index"].get<long>(), line).second) << "duplicate " << line;
  }
  return out;
}

std::vector<std::string> lines_of(const fs::path& file) {
  std::vector<std::string> out;
  std::istringstream in(read_file(file));
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

// One uninterrupted sweep (2 threads) shared by the tests that compare with it.
class SweepCommand : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    whole_ = new fs::path(temp_dir("sweep-whole"));
    const auto r = run_auvdive("sweep " + kSweep + " --quiet --jobs 2 --out " + quoted(*whole_));
    ASSERT_EQ(r.status, 0) << r.output;
  }
  static void TearDownTestSuite() {
    fs::remove_all(*whole_);
    delete whole_;
  }
  static fs::path* whole_;
};
fs::path* SweepCommand::whole_ = nullptr;

TEST_F(SweepCommand, WritesEveryFileWithTheRightCounts) {
  const fs::path& d = *whole_;
  for (const char* f :
       {"sweep.yaml", "runs.jsonl", "summary.csv", "summary.json", "figures/pass_rate.png",
        "figures/distributions.png", "figures/sensitivity.png"}) {
    EXPECT_TRUE(fs::exists(d / f)) << f;
  }
  EXPECT_EQ(read_file(d / "figures/pass_rate.png").substr(1, 3), "PNG");

  // runs.jsonl: one line per run, indices 0..5, each with its parts
  const auto runs = lines_by_index(d / "runs.jsonl");
  ASSERT_EQ(runs.size(), 6u);
  EXPECT_EQ(runs.begin()->first, 0);
  EXPECT_EQ(runs.rbegin()->first, 5);
  for (const auto& [index, line] : runs) {
    const auto j = nlohmann::json::parse(line);
    for (const char* k : {"index", "draw", "point", "seed", "controller", "parameters", "status",
                          "pass", "failed", "metrics"}) {
      EXPECT_TRUE(j.contains(k)) << k;
    }
    EXPECT_EQ(j["controller"], index % 2 == 0 ? "pid" : "pc-nmol");
    EXPECT_EQ(j["draw"], index / 2);
    EXPECT_TRUE(j["parameters"].contains("sensors.depth_noise_std"));
    EXPECT_TRUE(j["parameters"].contains("waves.seed"));
    EXPECT_TRUE(j["metrics"].contains("depth_rmse_settled"));
    EXPECT_FALSE(j["metrics"].contains("wall_time_s"));  // not reproducible, not recorded
    EXPECT_EQ(j["pass"].get<bool>(), j["failed"].empty());
  }

  // summary.csv: a header and one row per run, by index
  const auto csv = lines_of(d / "summary.csv");
  ASSERT_EQ(csv.size(), 7u);
  EXPECT_EQ(csv[0].substr(0, 46), "index,draw,point,seed,controller,status,pass,f");
  for (int i = 0; i < 6; ++i) EXPECT_EQ(csv[i + 1].substr(0, 2), std::to_string(i) + ",");

  // summary.json: the counts and the pass rates agree with the records
  const auto s = nlohmann::json::parse(read_file(d / "summary.json"));
  EXPECT_EQ(s["total_runs"], 6);
  EXPECT_EQ(s["completed"], 6);
  EXPECT_EQ(s["missing"], 0);
  long passed = 0, pid_passed = 0;
  for (const auto& [index, line] : runs) {
    const bool p = nlohmann::json::parse(line)["pass"];
    passed += p;
    pid_passed += p && index % 2 == 0;
  }
  EXPECT_EQ(s["passed"], passed);
  EXPECT_DOUBLE_EQ(s["pass_rate"].get<double>(), passed / 6.0);
  EXPECT_EQ(s["by_controller"]["pid"]["runs"], 3);
  EXPECT_DOUBLE_EQ(s["by_controller"]["pid"]["pass_rate"].get<double>(), pid_passed / 3.0);
  EXPECT_EQ(s["by_grid_point"].size(), 2u);
}

TEST_F(SweepCommand, OneThreadGivesTheSameRunsAsTwo) {
  const auto d = temp_dir("sweep-jobs1");
  const auto r = run_auvdive("sweep " + kSweep + " --quiet --jobs 1 --out " + quoted(d));
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(lines_by_index(d / "runs.jsonl"), lines_by_index(*whole_ / "runs.jsonl"));
  EXPECT_EQ(read_file(d / "summary.csv"), read_file(*whole_ / "summary.csv"));
  fs::remove_all(d);
}

TEST_F(SweepCommand, TheShardsTogetherAreTheWholeSweep) {
  const auto a = temp_dir("sweep-shard1"), b = temp_dir("sweep-shard2"), m = temp_dir("sweep-m");
  ASSERT_EQ(run_auvdive("sweep " + kSweep + " --quiet --shard 1/2 --out " + quoted(a)).status, 0);
  ASSERT_EQ(run_auvdive("sweep " + kSweep + " --quiet --shard 2/2 --out " + quoted(b)).status, 0);
  const auto ra = lines_by_index(a / "runs.jsonl"), rb = lines_by_index(b / "runs.jsonl");
  for (const auto& [i, line] : ra) EXPECT_EQ(i % 2, 0);
  for (const auto& [i, line] : rb) EXPECT_EQ(i % 2, 1);
  std::map<long, std::string> both = ra;
  both.insert(rb.begin(), rb.end());
  EXPECT_EQ(both, lines_by_index(*whole_ / "runs.jsonl"));

  // merge writes the canonical sorted form
  fs::remove_all(m);
  const auto r =
      run_auvdive("merge " + quoted(a) + " " + quoted(b) + " --quiet --out " + quoted(m));
  ASSERT_EQ(r.status, 0) << r.output;
  std::string sorted;
  for (const auto& [i, line] : both) sorted += line + "\n";
  EXPECT_EQ(read_file(m / "runs.jsonl"), sorted);
  EXPECT_EQ(read_file(m / "summary.csv"), read_file(*whole_ / "summary.csv"));
  const auto s = nlohmann::json::parse(read_file(m / "summary.json"));
  EXPECT_EQ(s["completed"], 6);
  EXPECT_TRUE(fs::exists(m / "figures/distributions.png"));

  // merging a shard with itself is no conflict, but it is half the sweep;
  // a conflicting duplicate is refused
  const auto half =
      run_auvdive("merge " + quoted(a) + " " + quoted(a) + " --quiet --out " + quoted(m / "again"));
  EXPECT_EQ(half.status, 1) << half.output;
  EXPECT_NE(half.output.find("3 of 6 runs are missing: index 1, 3, 5 (shard 2/2)"),
            std::string::npos)
      << half.output;
  const auto c = temp_dir("sweep-conflict");
  fs::copy(b, c, fs::copy_options::recursive);
  // run 0 of shard 1 with another value of a metric no criterion judges (a
  // record that claims another run's index fails the record check instead)
  auto j = nlohmann::ordered_json::parse(lines_by_index(a / "runs.jsonl").at(0));
  j["metrics"]["depth_iae"] = j["metrics"]["depth_iae"].get<double>() + 1.0;
  std::ofstream(c / "runs.jsonl", std::ios::app) << j.dump() << "\n";
  const auto conflict =
      run_auvdive("merge " + quoted(a) + " " + quoted(c) + " --out " + quoted(m / "conflict"));
  EXPECT_EQ(conflict.status, 2) << conflict.output;
  EXPECT_NE(conflict.output.find("run 0 is in"), std::string::npos) << conflict.output;
  for (const auto& p : {a, b, m, c}) fs::remove_all(p);
}

// A shard that failed or was cancelled is missing from the merge: the merge
// writes the runs it has, names the missing indices and their shard, and
// exits 1, so that a smaller study does not pass for the whole one.
TEST_F(SweepCommand, MergeWithAShardMissingNamesItsRunsAndExitsOne) {
  const auto a = temp_dir("sweep-third1"), c = temp_dir("sweep-third3"), m = temp_dir("sweep-mm");
  ASSERT_EQ(run_auvdive("sweep " + kSweep + " --quiet --shard 1/3 --out " + quoted(a)).status, 0);
  ASSERT_EQ(run_auvdive("sweep " + kSweep + " --quiet --shard 3/3 --out " + quoted(c)).status, 0);
  fs::remove_all(m);
  const auto r = run_auvdive("merge " + quoted(a) + " " + quoted(c) + " --out " + quoted(m));
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_NE(r.output.find("2 of 6 runs are missing: index 1, 4 (shard 2/3)"), std::string::npos)
      << r.output;
  // what there is, is written: the four runs of shards 1 and 3, counted as 4 of 6
  auto present = lines_by_index(*whole_ / "runs.jsonl");
  present.erase(1);
  present.erase(4);
  EXPECT_EQ(lines_by_index(m / "runs.jsonl"), present);
  const auto s = nlohmann::json::parse(read_file(m / "summary.json"));
  EXPECT_EQ(s["completed"], 4);
  EXPECT_EQ(s["missing"], 2);

  // a run that could not be run (an "error: ..." record) fails the merge too
  const auto e = temp_dir("sweep-errored");
  fs::copy(*whole_, e, fs::copy_options::recursive);
  std::string text;
  for (const auto& [i, line] : lines_by_index(e / "runs.jsonl")) {
    auto j = nlohmann::ordered_json::parse(line);
    if (i == 2) j["status"] = "error: the test says so";
    text += j.dump() + "\n";
  }
  std::ofstream(e / "runs.jsonl", std::ios::binary | std::ios::trunc) << text;
  const auto err = run_auvdive("merge " + quoted(e) + " --quiet --out " + quoted(m / "errored"));
  EXPECT_EQ(err.status, 1) << err.output;
  EXPECT_NE(err.output.find("1 of 6 runs could not be run: index 2"), std::string::npos)
      << err.output;
  EXPECT_EQ(err.output.find("missing"), std::string::npos) << err.output;
  for (const auto& p : {a, c, m, e}) fs::remove_all(p);
}

TEST_F(SweepCommand, AnInterruptedSweepResumesToTheSameRuns) {
  const auto d = temp_dir("sweep-resume");
  fs::copy(*whole_, d, fs::copy_options::recursive);
  // keep two complete lines and half of the third, as a kill mid-write leaves it
  const auto lines = lines_of(d / "runs.jsonl");
  ASSERT_EQ(lines.size(), 6u);
  {
    std::ofstream out(d / "runs.jsonl", std::ios::binary | std::ios::trunc);
    out << lines[0] << "\n" << lines[1] << "\n" << lines[2].substr(0, lines[2].size() / 2);
  }
  fs::remove(d / "summary.csv");
  const auto r = run_auvdive("sweep " + kSweep + " --jobs 2 --out " + quoted(d));
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("(2 resumed, 4 run now)"), std::string::npos) << r.output;
  EXPECT_EQ(lines_by_index(d / "runs.jsonl"), lines_by_index(*whole_ / "runs.jsonl"));
  EXPECT_EQ(read_file(d / "summary.csv"), read_file(*whole_ / "summary.csv"));

  // a finished sweep resumed runs nothing
  const auto again = run_auvdive("sweep " + kSweep + " --out " + quoted(d));
  EXPECT_EQ(again.status, 0);
  EXPECT_NE(again.output.find("(6 resumed, 0 run now)"), std::string::npos) << again.output;
  EXPECT_EQ(lines_of(d / "runs.jsonl").size(), 6u);

  // a half-written line that got its newline is dropped too
  {
    std::ofstream out(d / "runs.jsonl", std::ios::binary | std::ios::trunc);
    out << lines[0] << "\n" << lines[1].substr(0, 40) << "\n";
  }
  ASSERT_EQ(run_auvdive("sweep " + kSweep + " --quiet --out " + quoted(d)).status, 0);
  EXPECT_EQ(lines_by_index(d / "runs.jsonl"), lines_by_index(*whole_ / "runs.jsonl"));

  // a damaged line in the middle is not guessed at
  {
    std::ofstream out(d / "runs.jsonl", std::ios::binary | std::ios::trunc);
    out << lines[0] << "\n{broken\n" << lines[1] << "\n";
  }
  const auto bad = run_auvdive("sweep " + kSweep + " --quiet --out " + quoted(d));
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.output.find("line 2 is not a JSON object"), std::string::npos) << bad.output;
  fs::remove_all(d);
}

TEST_F(SweepCommand, MoreDrawsExtendTheSweepAndAnotherSweepIsRefused) {
  const auto d = temp_dir("sweep-extend");
  fs::copy(*whole_, d, fs::copy_options::recursive);
  const auto r = run_auvdive("sweep " + kSweep + " --set runs=4 --out " + quoted(d));
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("(6 resumed, 2 run now)"), std::string::npos) << r.output;
  const auto runs = lines_by_index(d / "runs.jsonl");
  EXPECT_EQ(runs.size(), 8u);
  for (const auto& [i, line] : lines_by_index(*whole_ / "runs.jsonl")) EXPECT_EQ(runs.at(i), line);

  const auto other = run_auvdive("sweep " + kSweep + " --set seed=12 --out " + quoted(d));
  EXPECT_EQ(other.status, 2);
  EXPECT_NE(other.output.find("holds results of another sweep"), std::string::npos) << other.output;
  const auto merge =
      run_auvdive("merge " + quoted(*whole_) + " " + quoted(d) + " --out " + quoted(d / "m"));
  EXPECT_EQ(merge.status, 0) << merge.output;  // same sweep, more draws: fine
  fs::remove_all(d);
}

TEST_F(SweepCommand, OneRunAloneReproducesItsRecord) {
  const auto runs = lines_by_index(*whole_ / "runs.jsonl");
  const auto r = run_auvdive("sweep " + kSweep + " --only 3 --quiet");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(r.output, runs.at(3) + "\n");

  // the printed `auvdive run` command gives the same metrics
  const auto loud = run_auvdive("sweep " + kSweep + " --only 3");
  const auto at = loud.output.find("repeat it with: auvdive run ");
  ASSERT_NE(at, std::string::npos) << loud.output;
  const std::string cmd = loud.output.substr(at + 24, loud.output.find('\n', at) - at - 24);
  const auto d = temp_dir("sweep-only");
  ASSERT_EQ(run_auvdive(cmd + " --quiet --out " + quoted(d)).status, 0) << cmd;
  const auto summary = nlohmann::json::parse(read_file(d / "summary.json"));
  const auto rec = nlohmann::json::parse(runs.at(3));
  for (const char* k : {"depth_iae", "depth_rmse_settled", "max_abs_pitch", "stern_travel"}) {
    EXPECT_EQ(summary[k], rec["metrics"][k]) << k;
  }
  fs::remove_all(d);
}

TEST(SweepCommandErrors, BadInputExitsTwoNamingTheKeyBeforeAnyRun) {
  const auto d = temp_dir("sweep-errors");
  struct Case {
    std::string text;
    std::string expect;
  };
  const std::vector<Case> cases = {
      {"base: {duration: 5}\nruns: 2\nrunz: 1\n", "runz: unknown key"},
      {"base: {duration: 5}\nruns: two\n", "runs: expected an integer"},
      {"base: {duration: 5}\nruns: 2\nparameters:\n  perturb.mas: {uniform: {min: 1, max: 2}}\n",
       "parameters.perturb.mas: unknown scenario key"},
      // a drawn value the scenario rejects: found before anything runs
      {"base: {duration: 5}\nruns: 2\nparameters:\n  sensors.delay_steps: {uniform: {min: 0, max: "
       "3}}\n",
       "sensors.delay_steps: expected an integer"},
      // a run that cannot be built (no such model): found before anything runs
      {"base: {duration: 5, plant: {type: mujoco, model: no_such_model.xml}}\nruns: 2\n",
       "run 0 cannot be built"},
  };
  int n = 0;
  for (const Case& c : cases) {
    const fs::path file = d / ("bad" + std::to_string(n++) + ".yaml");
    std::ofstream(file) << c.text;
    const fs::path out = d / ("out" + std::to_string(n));
    const auto r = run_auvdive("sweep " + quoted(file) + " --quiet --out " + quoted(out));
    EXPECT_EQ(r.status, 2) << c.text << r.output;
    EXPECT_NE(r.output.find(file.string()), std::string::npos) << r.output;
    EXPECT_NE(r.output.find(c.expect), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(out / "runs.jsonl")) << c.text;
  }
  // options
  EXPECT_EQ(run_auvdive("sweep " + kSweep + " --shard 3/2 --out " + quoted(d / "o")).status, 2);
  EXPECT_EQ(run_auvdive("sweep " + kSweep + " --shard x --out " + quoted(d / "o")).status, 2);
  EXPECT_EQ(run_auvdive("sweep " + kSweep + " --jobs 0 --out " + quoted(d / "o")).status, 2);
  EXPECT_EQ(run_auvdive("sweep " + kSweep + " --set runz=1 --out " + quoted(d / "o")).status, 2);
  EXPECT_EQ(run_auvdive("sweep no_such_sweep.yaml").status, 2);
  EXPECT_EQ(run_auvdive("merge " + quoted(d) + " --out " + quoted(d / "m")).status, 2);
  fs::remove_all(d);
}

}  // namespace
}  // namespace auvdive
