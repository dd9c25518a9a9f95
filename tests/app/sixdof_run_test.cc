// `auvdive run` on the 6-DOF model: the log's header comes from the plant
// actually built, so a 6-DOF run appends the contract's columns (roll,
// yaw, heading error, rudder, its command, the waves' sway force, roll and
// yaw moments) after wave_surge_force, and a vertical-plane run does not.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>

#include "tests/app/cli_test.h"

namespace auvdive {
namespace {

namespace fs = std::filesystem;
using testing::read_file;
using testing::run_auvdive;
using testing::temp_dir;

std::string header(const fs::path& log) {
  std::istringstream in(read_file(log));
  std::string line;
  std::getline(in, line);
  return line;
}

TEST(SixDofRun, LogHeaderCarriesTheContractColumns) {
  const fs::path dir = temp_dir("run-6dof");
  const auto r = run_auvdive(
      "run scenarios/dolphin_6dof_sea_state_3.yaml --quiet --set duration=1 "
      "--set controller.type=pid --out '" +
      dir.string() + "'");
  ASSERT_EQ(r.status, 0) << r.output;
  const std::string h = header(dir / "log.csv");
  const std::string tail =
      ",wave_surge_force,roll,yaw,heading_error,rudder,rudder_cmd,wave_sway_force,"
      "wave_roll_moment,wave_yaw_moment";
  ASSERT_GE(h.size(), tail.size());
  EXPECT_EQ(h.substr(h.size() - tail.size()), tail) << h;
  fs::remove_all(dir);
}

TEST(SixDofRun, VerticalPlaneLogHasNoneOfThem) {
  const fs::path dir = temp_dir("run-vertical");
  const auto r = run_auvdive(
      "run scenarios/dolphin_sea_state_3.yaml --quiet --set duration=1 "
      "--set controller.type=pid --out '" +
      dir.string() + "'");
  ASSERT_EQ(r.status, 0) << r.output;
  const std::string h = header(dir / "log.csv");
  EXPECT_EQ(h.substr(h.size() - std::string(",wave_surge_force").size()), ",wave_surge_force") << h;
  EXPECT_EQ(h.find("roll"), std::string::npos) << h;
  fs::remove_all(dir);
}

}  // namespace
}  // namespace auvdive
