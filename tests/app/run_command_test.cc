// End-to-end tests of `auvdive run`: the run directory, exit statuses,
// reproducibility.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "tests/app/cli_test.h"

namespace auvdive {
namespace {

using testing::read_file;
using testing::run_auvdive;
using testing::temp_dir;

TEST(RunCommand, WritesEveryFileOfTheRunDirectory) {
  const auto dir = temp_dir("run");
  const auto r =
      run_auvdive("run scenarios/paper_depth_keeping.yaml --quiet --out '" + dir.string() +
                  "' --set controller.type=pid --set observer.type=truth");
  ASSERT_EQ(r.status, 0) << r.output;

  // scenario.yaml: the resolved scenario, loadable again
  const std::string scenario = read_file(dir / "scenario.yaml");
  EXPECT_NE(scenario.find("bow_limit_deg: 30"), std::string::npos);
  EXPECT_NE(scenario.find("type: pid"), std::string::npos);

  // log.csv: the documented columns, one row per control period from t = 0
  std::istringstream log(read_file(dir / "log.csv"));
  std::string header, line;
  std::getline(log, header);
  for (const char* col :
       {"t", "depth", "pitch", "heave_vel", "pitch_rate", "depth_est", "pitch_est", "heave_vel_est",
        "pitch_rate_est", "bow_cmd", "stern_cmd", "bow", "stern", "depth_ref", "pitch_ref",
        "wave_heave_force", "wave_pitch_moment", "qp_iterations", "qp_status"}) {
    EXPECT_NE(("," + header + ",").find(std::string(",") + col + ","), std::string::npos) << col;
  }
  int rows = 0;
  std::string first;
  while (std::getline(log, line)) {
    if (rows == 0) first = line;
    ++rows;
  }
  EXPECT_EQ(rows, 1001);
  EXPECT_EQ(first.substr(0, 2), "0,");

  // summary.json: status and the documented metrics
  const auto j = nlohmann::json::parse(read_file(dir / "summary.json"));
  EXPECT_EQ(j["status"], "ok");
  for (const char* key :
       {"depth_iae", "depth_rmse_settled", "settling_time", "max_abs_pitch", "max_abs_bow",
        "max_abs_stern", "max_abs_bow_rate", "max_abs_stern_rate", "constraint_violations",
        "observer_rmse_heave_vel", "observer_rmse_pitch_rate", "solve_time_us_median",
        "solve_time_us_p99", "wall_time_s", "realtime_factor"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  EXPECT_EQ(j["constraint_violations"], 0);
  EXPECT_LT(j["settling_time"].get<double>(), 40.0);

  // timing.csv and the figures
  EXPECT_TRUE(std::filesystem::exists(dir / "timing.csv"));
  for (const char* fig : {"depth_pitch.png", "elevators.png"}) {
    const auto p = dir / "figures" / fig;
    ASSERT_TRUE(std::filesystem::exists(p)) << p;
    EXPECT_EQ(read_file(p).substr(1, 3), "PNG");
    EXPECT_GT(std::filesystem::file_size(p), 10000u);
  }
  std::filesystem::remove_all(dir);
}

TEST(RunCommand, TwoRunsWriteIdenticalLogs) {
  const auto a = temp_dir("repro-a"), b = temp_dir("repro-b");
  const std::string args = " --quiet --set sensors.depth_noise_std=0.02 --set duration=30 ";
  ASSERT_EQ(run_auvdive("run scenarios/paper_depth_keeping.yaml --out '" + a.string() + "'" + args)
                .status,
            0);
  ASSERT_EQ(run_auvdive("run scenarios/paper_depth_keeping.yaml --out '" + b.string() + "'" + args)
                .status,
            0);
  const std::string la = read_file(a / "log.csv");
  EXPECT_GT(la.size(), 1000u);
  EXPECT_EQ(la, read_file(b / "log.csv"));
  std::filesystem::remove_all(a);
  std::filesystem::remove_all(b);
}

TEST(RunCommand, ScenarioErrorsExitWithTwoAndNameTheKey) {
  auto r = run_auvdive("run scenarios/paper_depth_keeping.yaml --quiet --set controller.horizn=3");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("controller.horizn"), std::string::npos) << r.output;

  const auto dir = temp_dir("bad");
  std::ofstream(dir / "bad.yaml") << "name: bad\nplant:\n  type: paper\n  tymestep: 0.001\n";
  r = run_auvdive("run '" + (dir / "bad.yaml").string() + "' --quiet");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("bad.yaml"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("plant.tymestep"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("line 4"), std::string::npos) << r.output;

  std::ofstream(dir / "range.yaml") << "constraints: {pitch_limit_deg: 120}\n";
  r = run_auvdive("run '" + (dir / "range.yaml").string() + "' --quiet");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("constraints.pitch_limit_deg: expected a number in (0, 90] deg"),
            std::string::npos)
      << r.output;

  r = run_auvdive("run does/not/exist.yaml --quiet");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("does/not/exist.yaml"), std::string::npos) << r.output;
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace auvdive

namespace auvdive {
namespace {

// The paper's Fig. 2 set-up: ROSO and FOSO on the same data in one run.
TEST(RunCommand, ObserverComparisonRun) {
  const auto dir = testing::temp_dir("observers");
  const auto r = testing::run_auvdive(
      "run scenarios/paper_observers.yaml --quiet --set duration=30 "
      "--out '" +
      dir.string() + "'");
  ASSERT_EQ(r.status, 0) << r.output;
  const auto j = nlohmann::json::parse(testing::read_file(dir / "summary.json"));
  for (const char* obs : {"roso", "foso"}) {
    ASSERT_TRUE(j["observers"].contains(obs)) << j.dump();
    // both start 0.2 m/s off and converge: the RMS error is well under it
    EXPECT_GT(j["observers"][obs]["rmse_heave_vel"].get<double>(), 0.0);
    EXPECT_LT(j["observers"][obs]["rmse_heave_vel"].get<double>(), 0.05);
  }
  EXPECT_DOUBLE_EQ(j["observer_rmse_heave_vel"].get<double>(),
                   j["observers"]["roso"]["rmse_heave_vel"].get<double>());
  EXPECT_TRUE(std::filesystem::exists(dir / "figures" / "estimation.png"));
  // the log carries both estimates
  const std::string log = testing::read_file(dir / "log.csv");
  EXPECT_EQ(log.find("nan"), std::string::npos);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace auvdive
