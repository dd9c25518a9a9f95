// End-to-end tests of `auvdive waves`: its files, numbers and exit statuses.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <sstream>

#include "tests/app/cli_test.h"

namespace auvdive {
namespace {

using testing::read_file;
using testing::run_auvdive;
using testing::temp_dir;

TEST(WavesCommand, WritesTheSeriesTheSummaryAndTheFigures) {
  const auto dir = temp_dir("waves");
  const auto r = run_auvdive("waves scenarios/paper_depth_keeping.yaml --duration 60 --out '" +
                             dir.string() + "' --set waves.spectrum=pierson-moskowitz");
  ASSERT_EQ(r.status, 0) << r.output;

  // waves.csv: the documented columns at the control period from t = 0
  std::istringstream csv(read_file(dir / "waves.csv"));
  std::string line;
  std::getline(csv, line);
  EXPECT_EQ(line, "t,elevation,wave_heave_force,wave_pitch_moment");
  int rows = 0;
  while (std::getline(csv, line)) ++rows;
  EXPECT_EQ(rows, 601);

  // waves.json: the discretized sea and what the realization gave
  const auto j = nlohmann::json::parse(read_file(dir / "waves.json"));
  EXPECT_NEAR(j["m0"].get<double>() / (0.88 * 0.88 / 16), 1.0, 0.01);
  EXPECT_NEAR(j["hs_estimate"].get<double>() / 0.88, 1.0, 0.05);
  EXPECT_NEAR(j["realized_peak_period"].get<double>(), 7.5, 1.0);
  EXPECT_EQ(j["band"][0], 0.3);
  EXPECT_EQ(j["band"][1], 3.0);
  EXPECT_EQ(j["components"], 271);
  EXPECT_EQ(j["vehicle"]["depth"], 3.5);  // the depth reference, deeper than the start
  EXPECT_GT(j["heave_force_std"].get<double>(), 500.0);
  EXPECT_GT(j["pitch_moment_std"].get<double>(), 100.0);
  for (const char* fig : {"wave_loads.png", "wave_spectrum.png"}) {
    EXPECT_GT(std::filesystem::file_size(dir / "figures" / fig), 1000u) << fig;
  }

  // the same seed gives the same file, byte for byte
  const auto again = temp_dir("waves-again");
  ASSERT_EQ(run_auvdive("waves scenarios/paper_depth_keeping.yaml --duration 60 --out '" +
                        again.string() + "' --set waves.spectrum=pierson-moskowitz")
                .status,
            0);
  EXPECT_EQ(read_file(dir / "waves.csv"), read_file(again / "waves.csv"));
  std::filesystem::remove_all(dir);
  std::filesystem::remove_all(again);
}

TEST(WavesCommand, CalmSeaGivesZeroLoads) {
  const auto dir = temp_dir("waves-calm");
  const auto r = run_auvdive("waves scenarios/paper_depth_keeping.yaml --duration 5 --out '" +
                             dir.string() + "' --set waves.spectrum=none");
  ASSERT_EQ(r.status, 0) << r.output;
  const auto j = nlohmann::json::parse(read_file(dir / "waves.json"));
  EXPECT_EQ(j["heave_force_std"], 0.0);
  EXPECT_EQ(j["m0"], 0.0);
  std::filesystem::remove_all(dir);
}

TEST(WavesCommand, BadInputExitsWithTwo) {
  EXPECT_EQ(run_auvdive("waves scenarios/does_not_exist.yaml").status, 2);
  EXPECT_EQ(run_auvdive("waves scenarios/paper_depth_keeping.yaml --set waves.spectrum=foo").status,
            2);
  EXPECT_EQ(run_auvdive("waves scenarios/paper_depth_keeping.yaml --duration -3").status, 2);
}

}  // namespace
}  // namespace auvdive
