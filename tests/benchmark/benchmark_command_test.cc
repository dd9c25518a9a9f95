// End-to-end tests of `auvdive benchmark --quick`: the leaderboard's files
// and structure, its numbers against the runs' records and a run repeated
// alone, an entry of the --controllers list equal to the built-in it
// spells out, the same leaderboard on one and two threads and after an
// interruption and a resume, and the exit status of bad input.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <thread>

#include "tests/app/cli_test.h"

namespace auvdive {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using ::testing::HasSubstr;
using testing::read_file;
using testing::run_auvdive;
using testing::temp_dir;

const std::string kControllers = "pid,pc-nmol,mypid=controller.type=pid";

std::string quoted(const fs::path& p) {
  return "'" + p.string() + "'";
}

// The leaderboard without its machine-dependent part.
json reproducible(const fs::path& dir) {
  json j = json::parse(read_file(dir / "leaderboard.json"));
  j.erase("timing");
  return j;
}
std::string markdown_before_timing(const fs::path& dir) {
  const std::string md = read_file(dir / "leaderboard.md");
  return md.substr(0, md.find("## Timing"));
}

std::vector<json> records(const fs::path& runs_jsonl) {
  std::vector<json> out;
  std::istringstream in(read_file(runs_jsonl));
  for (std::string line; std::getline(in, line);) out.push_back(json::parse(line));
  return out;
}

class BenchmarkCommand : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    two_ = new fs::path(temp_dir("benchmark-two"));
    const auto r = run_auvdive("benchmark --quick --quiet --jobs 2 --controllers '" + kControllers +
                               "' --out " + quoted(*two_));
    ASSERT_EQ(r.status, 0) << r.output;
  }
  static void TearDownTestSuite() {
    fs::remove_all(*two_);
    delete two_;
  }
  static fs::path* two_;
};
fs::path* BenchmarkCommand::two_ = nullptr;

TEST_F(BenchmarkCommand, WritesTheLeaderboardWithItsStructure) {
  const fs::path& d = *two_;
  for (const char* f : {"leaderboard.json", "leaderboard.md", "figures/depth_rmse_by_sea_state.png",
                        "figures/depth_rmse_runs.png", "runs/pid/ss2_d3.5/runs.jsonl",
                        "runs/mypid/ss3_d3.5/sweep.yaml"}) {
    EXPECT_TRUE(fs::exists(d / f)) << f;
  }
  EXPECT_EQ(read_file(d / "figures/depth_rmse_by_sea_state.png").substr(1, 3), "PNG");
  const json j = json::parse(read_file(d / "leaderboard.json"));
  EXPECT_EQ(j["version"], "auvdive-depth-benchmark-1-quick");
  EXPECT_EQ(j["suite"]["seeds"], 2);
  for (const char* c : {"pid", "pc-nmol", "mypid"}) {
    for (const char* ss : {"ss2", "ss3"}) {
      const json& r = j["results"][c][ss];
      EXPECT_EQ(r["runs"], 4) << c << " " << ss;  // 2 headings x 1 depth x 2 seeds
      EXPECT_LE(r["depth_rmse"]["ci95_low"].get<double>(), r["depth_rmse"]["mean"].get<double>());
      EXPECT_GE(r["depth_rmse"]["ci95_high"].get<double>(), r["depth_rmse"]["mean"].get<double>());
      EXPECT_TRUE(j["timing"]["runs"][c][ss]["solve_time_us_median"].is_number());
      // the ratio is the mean over the bound's
      EXPECT_NEAR(r["ratio_to_bound"].get<double>(),
                  r["depth_rmse"]["mean"].get<double>() /
                      j["bound"]["by_sea_state"][ss]["depth_rmse"].get<double>(),
                  1e-12);
    }
  }
  // the bound: one entry per heading and depth, below every controller
  for (const char* ss : {"ss2", "ss3"}) {
    const json& b = j["bound"]["by_sea_state"][ss];
    EXPECT_EQ(b["conditions"].size(), 2u);
    EXPECT_LE(b["depth_rmse"].get<double>(), b["depth_rmse_deflection"].get<double>());
    for (const char* c : {"pid", "pc-nmol"}) {
      EXPECT_GT(j["results"][c][ss]["depth_rmse"]["mean"].get<double>(),
                b["depth_rmse_deflection"].get<double>());
    }
  }
  const std::string md = read_file(d / "leaderboard.md");
  EXPECT_THAT(md, HasSubstr("| pc-nmol | ss3 | 4 |"));
  EXPECT_THAT(md, HasSubstr("## Timing"));
}

// The leaderboard's numbers recomputed from the records: the mean of the
// per-seed means, the t-interval (t = 12.706 for 2 seeds), max pitch, the
// pitch violations; and one run repeated alone gives its record's summary.
TEST_F(BenchmarkCommand, NumbersAreThoseOfTheRuns) {
  const fs::path& d = *two_;
  const json j = json::parse(read_file(d / "leaderboard.json"));
  for (const char* c : {"pid", "pc-nmol"}) {
    for (const char* ss : {"ss2", "ss3"}) {
      const auto recs = records(d / "runs" / c / (std::string(ss) + "_d3.5") / "runs.jsonl");
      ASSERT_EQ(recs.size(), 4u);
      std::map<long, std::vector<double>> by_seed;
      double max_pitch = 0;
      long pitch_samples = 0;
      for (const json& r : recs) {
        EXPECT_EQ(r["status"], "ok");
        by_seed[r["draw"].get<long>()].push_back(r["metrics"]["depth_rmse_settled"].get<double>());
        max_pitch = std::max(max_pitch, r["metrics"]["max_abs_pitch"].get<double>());
        pitch_samples += r["metrics"]["violations"]["pitch"].get<long>();
      }
      ASSERT_EQ(by_seed.size(), 2u);
      const double m0 = (by_seed[0][0] + by_seed[0][1]) / 2,
                   m1 = (by_seed[1][0] + by_seed[1][1]) / 2;
      const double mean = (m0 + m1) / 2;
      const double half = 12.706 * std::abs(m0 - m1) / std::sqrt(2.0) / std::sqrt(2.0);
      const json& r = j["results"][c][ss];
      EXPECT_NEAR(r["depth_rmse"]["mean"].get<double>(), mean, 1e-12);
      EXPECT_NEAR(r["depth_rmse"]["ci95_high"].get<double>(), mean + half, 1e-9);
      EXPECT_NEAR(r["max_abs_pitch_deg"].get<double>(), max_pitch * 180 / M_PI, 1e-9);
      EXPECT_EQ(r["pitch_violation_samples"], pitch_samples);
    }
  }
  // run 1 of pc-nmol in sea state 3, alone, with its run directory
  const fs::path sub = d / "runs/pc-nmol/ss3_d3.5";
  const fs::path one = temp_dir("benchmark-one");
  const auto r = run_auvdive("sweep " + quoted(sub / "sweep.yaml") + " --quiet --only 1 --out " +
                             quoted(one / "run"));
  ASSERT_EQ(r.status, 0) << r.output;
  const json summary = json::parse(read_file(one / "run/summary.json"));
  json rec;
  for (const json& x : records(sub / "runs.jsonl")) {
    if (x["index"] == 1) rec = x;
  }
  EXPECT_EQ(summary["depth_rmse_settled"], rec["metrics"]["depth_rmse_settled"]);
  EXPECT_EQ(summary["max_abs_pitch"], rec["metrics"]["max_abs_pitch"]);
  EXPECT_EQ(summary["bow_travel"], rec["metrics"]["bow_travel"]);
  fs::remove_all(one);
}

// An entry that spells a controller out by its scenario keys meets the same
// seas and gives the same results as the built-in name.
TEST_F(BenchmarkCommand, AListEntryOfScenarioKeysEqualsTheBuiltIn) {
  const json j = json::parse(read_file(*two_ / "leaderboard.json"));
  EXPECT_EQ(j["results"]["mypid"], j["results"]["pid"]);
  EXPECT_EQ(j["controllers"][2]["overrides"]["controller.type"], "pid");
}

TEST_F(BenchmarkCommand, OneThreadGivesTheSameLeaderboard) {
  const fs::path one = temp_dir("benchmark-jobs1");
  const auto r = run_auvdive("benchmark --quick --quiet --jobs 1 --controllers '" + kControllers +
                             "' --out " + quoted(one));
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(reproducible(one), reproducible(*two_));
  EXPECT_EQ(markdown_before_timing(one), markdown_before_timing(*two_));
  // the figures hold no timing: byte for byte
  for (const char* f : {"figures/depth_rmse_by_sea_state.png", "figures/depth_rmse_runs.png"}) {
    EXPECT_EQ(read_file(one / f), read_file(*two_ / f)) << f;
  }
  fs::remove_all(one);
}

// A resume after records were lost (a whole sweep, all but one record of
// another, and a half-written last line) runs what is missing and gives
// the same leaderboard.
TEST_F(BenchmarkCommand, AResumeAfterLostRecordsGivesTheSameLeaderboard) {
  const fs::path d = temp_dir("benchmark-resume");
  fs::copy(*two_, d, fs::copy_options::recursive | fs::copy_options::overwrite_existing);
  fs::remove(d / "leaderboard.json");
  fs::remove(d / "leaderboard.md");
  fs::remove_all(d / "runs/pc-nmol/ss3_d3.5");
  const fs::path cut = d / "runs/pid/ss2_d3.5/runs.jsonl";
  std::istringstream in(read_file(cut));
  std::string first, second;
  std::getline(in, first);
  std::getline(in, second);
  {
    std::ofstream out(cut, std::ios::binary | std::ios::trunc);
    out << first << "\n" << second.substr(0, second.size() / 2);
  }
  const auto r = run_auvdive("benchmark --quick --jobs 2 --controllers '" + kControllers +
                             "' --out " + quoted(d));
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("(17 resumed, 7 run now)"));
  EXPECT_EQ(reproducible(d), reproducible(*two_));
  EXPECT_EQ(markdown_before_timing(d), markdown_before_timing(*two_));
  fs::remove_all(d);
}

// Shards into two directories, `auvdive merge` of each sweep, and the
// benchmark on the merged directory (which then has nothing to run) give
// the leaderboard of the whole benchmark.
TEST_F(BenchmarkCommand, ShardsMergedGiveTheSameLeaderboard) {
  const fs::path d = temp_dir("benchmark-shards");
  const std::string common =
      "benchmark --quick --quiet --jobs 1 --controllers '" + kControllers + "'";
  for (int i = 1; i <= 2; ++i) {
    const auto r = run_auvdive(common + " --shard " + std::to_string(i) + "/2 --out " +
                               quoted(d / ("shard" + std::to_string(i))));
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_FALSE(fs::exists(d / ("shard" + std::to_string(i)) / "leaderboard.json"));
  }
  for (const auto& c : fs::directory_iterator(d / "shard1/runs")) {
    for (const auto& s : fs::directory_iterator(c.path())) {
      const std::string sub = c.path().filename().string() + "/" + s.path().filename().string();
      const auto r =
          run_auvdive("merge --quiet " + quoted(d / "shard1/runs" / sub) + " " +
                      quoted(d / "shard2/runs" / sub) + " --out " + quoted(d / "all/runs" / sub));
      ASSERT_EQ(r.status, 0) << r.output;
    }
  }
  const auto r =
      run_auvdive(common.substr(0, common.find(" --quiet")) + " --jobs 1 --controllers '" +
                  kControllers + "' --out " + quoted(d / "all"));
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("(24 resumed, 0 run now)"));
  EXPECT_EQ(reproducible(d / "all"), reproducible(*two_));
  fs::remove_all(d);
}

// Starts `auvdive ARGS...`, sends SIGINT once `started` exists, returns the wait status.
int run_and_interrupt(const std::vector<std::string>& args, const fs::path& log,
                      const fs::path& started) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    if (::chdir(AUVDIVE_SOURCE_DIR) != 0) ::_exit(127);
    FILE* out = std::fopen(log.c_str(), "w");
    if (out) {
      ::dup2(::fileno(out), 1);
      ::dup2(::fileno(out), 2);
    }
    std::vector<char*> argv;
    argv.push_back(const_cast<char*>(AUVDIVE_BINARY));
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    ::execv(AUVDIVE_BINARY, argv.data());
    ::_exit(127);
  }
  for (int i = 0; i < 3000 && !fs::exists(started); ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  ::kill(pid, SIGINT);
  int status = 0;
  ::waitpid(pid, &status, 0);
  return status;
}

// SIGINT during the suite: exit 130, no leaderboard; the same command
// resumes to the leaderboard of an uninterrupted benchmark.
TEST(BenchmarkInterrupt, AnInterruptedBenchmarkResumesToTheSameLeaderboard) {
  const fs::path d = temp_dir("benchmark-interrupt");
  const fs::path whole = temp_dir("benchmark-interrupt-whole");
  // PID alone, 100 s runs: a few seconds in all
  const std::vector<std::string> args = {"benchmark",     "--quick", "--quiet", "--jobs",      "1",
                                         "--controllers", "pid",     "--set",   "duration=100"};
  std::vector<std::string> a = args;
  a.push_back("--out");
  a.push_back(d.string());
  const int status =
      run_and_interrupt(a, d.parent_path() / "benchmark-interrupt.log", d / "runs/pid");
  const std::string log = read_file(d.parent_path() / "benchmark-interrupt.log");
  ASSERT_TRUE(WIFEXITED(status)) << log;
  EXPECT_EQ(WEXITSTATUS(status), 130) << log;
  EXPECT_THAT(log, HasSubstr("interrupted"));
  EXPECT_FALSE(fs::exists(d / "leaderboard.json"));

  std::string line;
  for (const std::string& x : args) line += " '" + x + "'";
  const auto resumed = run_auvdive(line + " --out " + quoted(d));
  ASSERT_EQ(resumed.status, 0) << resumed.output;
  const auto fresh = run_auvdive(line + " --out " + quoted(whole));
  ASSERT_EQ(fresh.status, 0) << fresh.output;
  EXPECT_EQ(reproducible(d), reproducible(whole));
  fs::remove_all(d);
  fs::remove_all(whole);
}

TEST(BenchmarkInput, BadControllersAndKeysExitTwoNamingThem) {
  const fs::path d = temp_dir("benchmark-bad");
  struct Case {
    std::string args, expected;
  };
  for (const Case& c : std::vector<Case>{
           {"--controllers pid,foo",
            "unknown controller 'foo'; expected one of: pid, pc-nmol, npc, pc-nmol-wave"},
           {"--controllers Pid", "'Pid': a controller name is lower-case letters"},
           {"--controllers pid,pid", "'pid' is listed twice"},
           {"--controllers 'x=controller.nope=1'", "--controllers x: controller.nope"},
           {"--controllers 'x=controller.type=lqr'", "--controllers x: controller.type"},
           {"--controllers 'x=controller.type'", "expected KEY=VALUE"},
           {"--set waves.significant_height=1", "--set waves.significant_height"},
           {"--set nope=1", "--set nope"},
       }) {
    const auto r = run_auvdive("benchmark --quick --quiet " + c.args + " --out " + quoted(d));
    EXPECT_EQ(r.status, 2) << c.args << ": " << r.output;
    EXPECT_THAT(r.output, HasSubstr(c.expected)) << c.args;
    EXPECT_FALSE(fs::exists(d / "runs")) << c.args << ": nothing runs";
  }
  fs::remove_all(d);
}

}  // namespace
}  // namespace auvdive
