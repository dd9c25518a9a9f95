// SIGINT and SIGTERM: a run writes summary.json with status "interrupted"
// and the rows so far and exits 128 + the signal; a sweep starts no new
// run, leaves runs.jsonl consistent and resumes to the whole sweep.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <thread>

#include "tests/app/cli_test.h"

namespace auvdive {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using testing::read_file;
using testing::run_auvdive;
using testing::temp_dir;

// Starts `auvdive ARGS...` in the source tree (output to log), sends sig
// once `started` exists (the command has passed its set-up and installed
// its handlers), and returns the raw wait status.
int run_and_signal(const std::vector<std::string>& args, const fs::path& log, int sig,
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
  for (int i = 0; i < 2000 && !fs::exists(started); ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  ::kill(pid, sig);
  int status = 0;
  ::waitpid(pid, &status, 0);
  return status;
}

int lines(const std::string& text) {
  return static_cast<int>(std::count(text.begin(), text.end(), '\n'));
}

// PC-NMOL on the paper plant for 10000 s: a second or more after log.csv appears.
const std::vector<std::string> kLongRun = {"run", "scenarios/paper_depth_keeping.yaml", "--quiet",
                                           "--set", "duration=10000"};

void expect_interrupted_run(int sig, int expected_exit) {
  const fs::path dir = temp_dir("interrupt-" + std::to_string(sig));
  std::vector<std::string> args = kLongRun;
  args.push_back("--out");
  args.push_back(dir.string());
  const int status =
      run_and_signal(args, dir.parent_path() / ("interrupt-" + std::to_string(sig) + ".log"), sig,
                     dir / "log.csv");
  const std::string out =
      read_file(dir.parent_path() / ("interrupt-" + std::to_string(sig) + ".log"));
  ASSERT_TRUE(WIFEXITED(status)) << "killed by the signal: " << out;
  EXPECT_EQ(WEXITSTATUS(status), expected_exit) << out;
  EXPECT_THAT(out, HasSubstr("interrupted"));

  const auto j = nlohmann::json::parse(read_file(dir / "summary.json"));
  EXPECT_EQ(j["status"], "interrupted");
  const double simulated = j["simulated_time"].get<double>();
  EXPECT_GE(simulated, 0.0);
  EXPECT_LT(simulated, 10000.0);
  // log.csv holds every row up to the stop, and whole lines: header + rows
  const std::string log = read_file(dir / "log.csv");
  EXPECT_EQ(log.back(), '\n');
  EXPECT_EQ(lines(log), 1 + static_cast<int>(std::lround(simulated / 0.1)) + 1);
  fs::remove_all(dir);
}

TEST(Interrupt, SigintStopsARunWithStatusInterrupted) {
  expect_interrupted_run(SIGINT, 130);
}

TEST(Interrupt, SigtermStopsARunWithStatusInterrupted) {
  expect_interrupted_run(SIGTERM, 143);
}

TEST(Interrupt, AnInterruptedSweepLeavesItsRecordsConsistentAndResumes) {
  const fs::path dir = temp_dir("interrupt-sweep");
  const fs::path log = dir.parent_path() / "interrupt-sweep.log";
  // six 5000 s runs on one thread; the signal comes during the first one
  const std::vector<std::string> args = {
      "sweep", "tests/sweep/paper_sweep.yaml", "--quiet", "--jobs",    "1",
      "--set", "parameters.duration=5000",     "--out",   dir.string()};
  const int status = run_and_signal(args, log, SIGINT, dir / "runs.jsonl");
  const std::string out = read_file(log);
  ASSERT_TRUE(WIFEXITED(status)) << out;
  EXPECT_EQ(WEXITSTATUS(status), 130) << out;
  EXPECT_THAT(out, HasSubstr("interrupted"));

  // every line a whole record of a finished run, none interrupted
  std::istringstream in(read_file(dir / "runs.jsonl"));
  int done = 0;
  for (std::string line; std::getline(in, line); ++done) {
    const auto j = nlohmann::json::parse(line);
    EXPECT_NE(j["status"], "interrupted");
  }
  EXPECT_LT(done, 6);
  EXPECT_EQ(nlohmann::json::parse(read_file(dir / "summary.json"))["completed"], done);

  // the same command finishes the sweep
  std::string cmd;
  for (size_t i = 0; i + 2 < args.size(); ++i) cmd += "'" + args[i] + "' ";
  const auto r = run_auvdive(cmd + "--out '" + dir.string() + "'");
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(nlohmann::json::parse(read_file(dir / "summary.json"))["completed"], 6);
  fs::remove_all(dir);
  fs::remove(log);
}

}  // namespace
}  // namespace auvdive
