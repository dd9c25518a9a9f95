// trajectory.csv names the scenario it was recorded for, and its write
// errors are reported.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "src/sim/sweep.h"
#include "src/sim/trajectory.h"

namespace auvdive {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

fs::path fresh_dir(const std::string& name) {
  const fs::path d =
      fs::temp_directory_path() / ("auvdive-trajectory-" + name + "-" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

void record(const fs::path& path, const std::string& scenario) {
  TrajectoryWriter w(path.string(), 10.0, 1, scenario);
  const double q = 0.5;
  for (int k = 0; k < 5; ++k) {
    if (w.due(0.1 * k)) w.write(0.1 * k, &q, 1, 0, 0, 0, 1, 0);
  }
  w.close();
}

TEST(TrajectoryFingerprint, TheFirstLineNamesTheScenarioAndReadsBack) {
  const fs::path d = fresh_dir("roundtrip");
  const std::string scenario = "name: a\nduration: 1\n";
  record(d / "trajectory.csv", scenario);
  const Trajectory tr = read_trajectory((d / "trajectory.csv").string());
  EXPECT_EQ(tr.rows(), 5);
  char hex[32];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(fnv1a64(scenario)));
  EXPECT_EQ(tr.scenario_fingerprint, hex);
  EXPECT_EQ(scenario_fingerprint(scenario), hex);

  std::ofstream(d / "scenario.yaml") << scenario;
  EXPECT_NO_THROW(
      check_trajectory_scenario((d / "trajectory.csv").string(), (d / "scenario.yaml").string()));
  std::ofstream(d / "scenario.yaml", std::ios::trunc) << "name: a\nduration: 2\n";
  try {
    check_trajectory_scenario((d / "trajectory.csv").string(), (d / "scenario.yaml").string());
    ADD_FAILURE() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), HasSubstr("recorded for another scenario"));
    EXPECT_THAT(e.what(), HasSubstr((d / "scenario.yaml").string()));
  }
  fs::remove_all(d);
}

TEST(TrajectoryFingerprint, ATrajectoryWithoutTheLineIsAccepted) {
  const fs::path d = fresh_dir("legacy");
  record(d / "trajectory.csv", "");
  std::ofstream(d / "scenario.yaml") << "name: b\n";
  EXPECT_EQ(read_trajectory((d / "trajectory.csv").string()).scenario_fingerprint, "");
  EXPECT_NO_THROW(
      check_trajectory_scenario((d / "trajectory.csv").string(), (d / "scenario.yaml").string()));
  fs::remove_all(d);
}

TEST(TrajectoryFingerprint, AFullDiskIsReportedNamingTheFile) {
  const fs::path d = fresh_dir("full");
  fs::create_symlink("/dev/full", d / "trajectory.csv");
  try {
    record(d / "trajectory.csv", "name: c\n");
    ADD_FAILURE() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_THAT(e.what(), HasSubstr((d / "trajectory.csv").string() + ": cannot write"));
  }
  fs::remove_all(d);
}

}  // namespace
}  // namespace auvdive
