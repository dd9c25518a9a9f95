// The run directory of `auvdive run`: a directory that is not one is
// refused, an earlier run's outputs do not survive a new run, render checks
// that the trajectory belongs to the scenario, the default directory stays
// in renders/, and a directory is no scenario file.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "tests/app/cli_test.h"

namespace auvdive {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using testing::read_file;
using testing::run_auvdive;
using testing::temp_dir;

std::string quoted(const fs::path& p) {
  return "'" + p.string() + "'";
}

const std::string kMujoco =
    "run scenarios/dolphin_sea_state_3.yaml --quiet --set duration=0.5 "
    "--set controller.type=pid";
const std::string kPaper =
    "run scenarios/paper_depth_keeping.yaml --quiet --set duration=5 --set controller.type=pid "
    "--set observer.type=truth";

TEST(RunDirectory, ANonEmptyDirectoryThatIsNoRunDirectoryIsRefused) {
  const fs::path dir = temp_dir("run-not-a-run-dir");
  std::ofstream(dir / "notes.txt") << "mine\n";
  const auto r = run_auvdive(kPaper + " --out " + quoted(dir));
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr(dir.string() + ": not empty and not a run directory"));
  EXPECT_EQ(read_file(dir / "notes.txt"), "mine\n");
  EXPECT_FALSE(fs::exists(dir / "log.csv"));
  fs::remove_all(dir);
}

TEST(RunDirectory, AReusedRunDirectoryKeepsNoStaleOutputs) {
  const fs::path dir = temp_dir("run-reused");
  // a MuJoCo run with an observer: trajectory.csv and the estimation figure
  ASSERT_EQ(run_auvdive(kMujoco + " --out " + quoted(dir)).status, 0);
  ASSERT_TRUE(fs::exists(dir / "trajectory.csv"));
  ASSERT_TRUE(fs::exists(dir / "figures" / "estimation.png"));
  fs::create_directories(dir / "frames");
  std::ofstream(dir / "frames" / "frame_00000.png") << "old frame";
  std::ofstream(dir / "video.mp4") << "old video";

  // a paper-plant run without an observer into the same directory
  const auto r = run_auvdive(kPaper + " --out " + quoted(dir));
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_FALSE(fs::exists(dir / "trajectory.csv"));
  EXPECT_FALSE(fs::exists(dir / "frames"));
  EXPECT_FALSE(fs::exists(dir / "video.mp4"));
  EXPECT_FALSE(fs::exists(dir / "figures" / "estimation.png"));
  EXPECT_TRUE(fs::exists(dir / "figures" / "depth_pitch.png"));
  EXPECT_THAT(read_file(dir / "scenario.yaml"), HasSubstr("type: paper"));
  fs::remove_all(dir);
}

TEST(RunDirectory, RenderRefusesATrajectoryOfAnotherScenario) {
  const fs::path dir = temp_dir("run-render-mismatch");
  ASSERT_EQ(run_auvdive(kMujoco + " --out " + quoted(dir)).status, 0);
  EXPECT_THAT(read_file(dir / "trajectory.csv").substr(0, 24), "# scenario.yaml fnv1a64 ");
  // the scenario beside the trajectory is not the one it was recorded for
  std::string scenario = read_file(dir / "scenario.yaml");
  scenario.replace(scenario.find("duration: 0.5"), 13, "duration: 0.6");
  std::ofstream(dir / "scenario.yaml", std::ios::trunc) << scenario;
  const auto r = run_auvdive("render " + quoted(dir) + " --quiet --no-video");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_THAT(r.output,
              HasSubstr((dir / "trajectory.csv").string() + " was recorded for another scenario"));
  EXPECT_FALSE(fs::exists(dir / "frames"));
  fs::remove_all(dir);
}

TEST(RunDirectory, TheDefaultDirectoryStaysInRenders) {
  for (const char* name : {"'../../escaped'", "'..'", "'a/b'"}) {
    const auto r = run_auvdive(kPaper + " --set name=" + name);
    EXPECT_EQ(r.status, 2) << name << ": " << r.output;
    EXPECT_THAT(r.output, HasSubstr("name: ")) << name;
    const auto w = run_auvdive("waves scenarios/paper_depth_keeping.yaml --duration 5 --set name=" +
                               std::string(name));
    EXPECT_EQ(w.status, 2) << name << ": " << w.output;
    EXPECT_THAT(w.output, HasSubstr("name: ")) << name;
  }
  EXPECT_FALSE(fs::exists(fs::path(AUVDIVE_SOURCE_DIR).parent_path() / "escaped"));
}

TEST(RunDirectory, ADirectoryIsNoScenarioFile) {
  const fs::path dir = temp_dir("run-dir-scenario");
  const auto r = run_auvdive("run " + quoted(dir) + " --quiet --out " + quoted(dir / "out"));
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr(dir.string() + ": is a directory, not the scenario file"));
  EXPECT_FALSE(fs::exists(dir / "out"));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace auvdive
