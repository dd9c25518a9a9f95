// Files that cannot be written: a directory in the way of a file, a full
// disk (/dev/full fails every write with ENOSPC), a figure whose place is
// taken. Every command names the file, exits 1 and still writes what it can.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "tests/app/cli_test.h"

namespace auvdive {
namespace {

namespace fs = std::filesystem;
using testing::read_file;
using testing::run_auvdive;
using testing::temp_dir;

const std::string kQuickRun =
    "run scenarios/paper_depth_keeping.yaml --quiet --set duration=20 --set controller.type=pid";

std::string quoted(const fs::path& p) {
  return "'" + p.string() + "'";
}

int count_lines(const std::string& text) {
  return static_cast<int>(std::count(text.begin(), text.end(), '\n'));
}

// A finished run directory to break one file of.
fs::path finished_run(const std::string& name) {
  const fs::path dir = temp_dir(name);
  const auto r = run_auvdive(kQuickRun + " --out " + quoted(dir));
  EXPECT_EQ(r.status, 0) << r.output;
  return dir;
}

void full_disk_at(const fs::path& file) {
  fs::remove_all(file);
  fs::create_symlink("/dev/full", file);
}

TEST(OutputFailure, RunWithSummaryOnAFullDiskNamesItAndWritesTheRest) {
  const fs::path dir = finished_run("full-summary");
  fs::remove(dir / "log.csv");
  full_disk_at(dir / "summary.json");
  const auto r = run_auvdive(kQuickRun + " --out " + quoted(dir));
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_NE(r.output.find((dir / "summary.json").string()), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("No space left on device"), std::string::npos) << r.output;
  // the log is whole: header and 201 rows (0 to 20 s at 0.1 s)
  EXPECT_EQ(count_lines(read_file(dir / "log.csv")), 202);
  EXPECT_EQ(count_lines(read_file(dir / "timing.csv")), 202);
  fs::remove_all(dir);
}

TEST(OutputFailure, RunWithTheLogOnAFullDiskNamesItAndWritesTheSummary) {
  const fs::path dir = finished_run("full-log");
  fs::remove(dir / "summary.json");
  full_disk_at(dir / "log.csv");
  const auto r = run_auvdive(kQuickRun + " --out " + quoted(dir));
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_NE(r.output.find((dir / "log.csv").string() + ": cannot write: No space left on device"),
            std::string::npos)
      << r.output;
  const auto j = nlohmann::json::parse(read_file(dir / "summary.json"));
  EXPECT_EQ(j["status"], "ok");
  EXPECT_EQ(j["controller"], "pid");
  fs::remove_all(dir);
}

TEST(OutputFailure, RunWithADirectoryInPlaceOfTheSummaryNamesIt) {
  const fs::path dir = finished_run("dir-summary");
  fs::remove(dir / "summary.json");
  fs::create_directory(dir / "summary.json");
  const auto r = run_auvdive(kQuickRun + " --out " + quoted(dir));
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_NE(r.output.find((dir / "summary.json").string() + ": cannot open for writing"),
            std::string::npos)
      << r.output;
  EXPECT_EQ(count_lines(read_file(dir / "log.csv")), 202);
  fs::remove_all(dir);
}

TEST(OutputFailure, RunWithADirectoryInPlaceOfTheLogNamesItAndWritesTheSummary) {
  const fs::path dir = finished_run("dir-log");
  fs::remove(dir / "log.csv");
  fs::remove(dir / "timing.csv");
  fs::create_directory(dir / "log.csv");
  const auto r = run_auvdive(kQuickRun + " --out " + quoted(dir));
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_NE(r.output.find((dir / "log.csv").string()), std::string::npos) << r.output;
  EXPECT_TRUE(fs::is_regular_file(dir / "timing.csv"));
  EXPECT_EQ(nlohmann::json::parse(read_file(dir / "summary.json"))["status"], "ok");
  fs::remove_all(dir);
}

TEST(OutputFailure, RunDirectoryBehindAFileNamesIt) {
  const fs::path dir = temp_dir("run-behind-file");
  std::ofstream(dir / "plain") << "a file\n";
  const auto r = run_auvdive(kQuickRun + " --out " + quoted(dir / "plain" / "run"));
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_NE(r.output.find((dir / "plain").string()), std::string::npos) << r.output;
  fs::remove_all(dir);
}

TEST(OutputFailure, SweepTablesOnAFullDiskNameTheFile) {
  const fs::path dir = temp_dir("sweep-full");
  full_disk_at(dir / "summary.csv");
  const auto r = run_auvdive(
      "sweep tests/sweep/paper_sweep.yaml --quiet --jobs 2 --set runs=1 "
      "--out " +
      quoted(dir));
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_NE(r.output.find((dir / "summary.csv").string()), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("No space left on device"), std::string::npos) << r.output;
  // the records and the other files are there
  EXPECT_EQ(count_lines(read_file(dir / "runs.jsonl")), 2);
  EXPECT_EQ(nlohmann::json::parse(read_file(dir / "summary.json"))["completed"], 2);
  EXPECT_TRUE(fs::is_regular_file(dir / "figures" / "pass_rate.png"));
  fs::remove_all(dir);
}

// PLplot used to end the process ("PLPLOT ERROR, IMMEDIATE EXIT") here.
TEST(OutputFailure, SweepFiguresBlockedByAFileFailLikeAnyWrite) {
  const fs::path dir = temp_dir("sweep-figures");
  std::ofstream(dir / "figures") << "not a directory\n";
  const auto r = run_auvdive(
      "sweep tests/sweep/paper_sweep.yaml --quiet --jobs 2 --set runs=1 "
      "--out " +
      quoted(dir));
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_EQ(r.output.find("PLPLOT"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find((dir / "figures").string()), std::string::npos) << r.output;
  EXPECT_EQ(nlohmann::json::parse(read_file(dir / "summary.json"))["completed"], 2);
  EXPECT_EQ(count_lines(read_file(dir / "summary.csv")), 3);
  fs::remove_all(dir);
}

TEST(OutputFailure, MergeOntoAFullDiskNamesTheFile) {
  const fs::path dir = temp_dir("merge-full");
  ASSERT_EQ(run_auvdive("sweep tests/sweep/paper_sweep.yaml --quiet --set runs=1 --out " +
                        quoted(dir / "a"))
                .status,
            0);
  fs::create_directories(dir / "m");
  full_disk_at(dir / "m" / "summary.csv");
  const auto r = run_auvdive("merge " + quoted(dir / "a") + " --quiet --out " + quoted(dir / "m"));
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_NE(r.output.find((dir / "m" / "summary.csv").string()), std::string::npos) << r.output;
  EXPECT_EQ(nlohmann::json::parse(read_file(dir / "m" / "summary.json"))["completed"], 2);
  fs::remove_all(dir);
}

TEST(OutputFailure, CompareFigureBlockedByADirectoryNamesItAndWritesTheTable) {
  const fs::path dir = temp_dir("compare-blocked");
  ASSERT_EQ(run_auvdive(kQuickRun + " --out " + quoted(dir / "a")).status, 0);
  fs::create_directories(dir / "cmp" / "fig4_depth_pitch.png");
  const auto r = run_auvdive("compare " + quoted(dir / "a") + " --out " + quoted(dir / "cmp"));
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_EQ(r.output.find("PLPLOT"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find((dir / "cmp" / "fig4_depth_pitch.png").string()), std::string::npos)
      << r.output;
  EXPECT_TRUE(fs::is_regular_file(dir / "cmp" / "fig5_elevators.png"));
  EXPECT_NE(read_file(dir / "cmp" / "metrics.md").find("| pid + roso"), std::string::npos);
  fs::remove_all(dir);
}

TEST(OutputFailure, CompareTableOnAFullDiskNamesIt) {
  const fs::path dir = temp_dir("compare-full");
  ASSERT_EQ(run_auvdive(kQuickRun + " --out " + quoted(dir / "a")).status, 0);
  fs::create_directories(dir / "cmp");
  full_disk_at(dir / "cmp" / "metrics.md");
  const auto r = run_auvdive("compare " + quoted(dir / "a") + " --out " + quoted(dir / "cmp"));
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_NE(r.output.find((dir / "cmp" / "metrics.md").string()), std::string::npos) << r.output;
  fs::remove_all(dir);
}

TEST(OutputFailure, WavesOnAFullDiskNameTheFileAndWriteTheRest) {
  const fs::path dir = temp_dir("waves-full");
  full_disk_at(dir / "waves.json");
  std::ofstream(dir / "figures") << "not a directory\n";
  const auto r = run_auvdive("waves scenarios/paper_depth_keeping.yaml --duration 20 --out " +
                             quoted(dir) + " --set waves.spectrum=pierson-moskowitz");
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_NE(r.output.find((dir / "waves.json").string()), std::string::npos) << r.output;
  EXPECT_NE(r.output.find((dir / "figures").string()), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("PLPLOT"), std::string::npos) << r.output;
  EXPECT_EQ(count_lines(read_file(dir / "waves.csv")), 202);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace auvdive
