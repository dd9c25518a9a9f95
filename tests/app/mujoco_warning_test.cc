// MuJoCo's warnings go to auvdive's handler from the start: an MJCF with a
// NaN (MuJoCo warns while loading it) leaves no MUJOCO_LOG.TXT in the
// working directory, and the run is refused naming the model.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "tests/app/cli_test.h"

namespace auvdive {
namespace {

TEST(MujocoWarnings, AnMjcfWithANanLeavesNoMujocoLogAndIsNamed) {
  const auto dir = testing::temp_dir("mjnan");
  std::string model =
      testing::read_file(std::string(AUVDIVE_SOURCE_DIR) + "/models/dolphin_mk2.xml");
  const std::string density = "<numeric name=\"water_density\" data=\"1025\"/>";
  const auto at = model.find(density);
  ASSERT_NE(at, std::string::npos);
  model.replace(at, density.size(), "<numeric name=\"water_density\" data=\"nan\"/>");
  std::ofstream(dir / "nan_vehicle.xml") << model;
  std::ofstream(dir / "nan.yaml") << "name: nan\nduration: 1\nplant:\n  type: mujoco\n"
                                     "  model: nan_vehicle.xml\n";
  // Run in the temporary directory: that is where MuJoCo would write its log.
  const std::string cmd =
      "cd '" + dir.string() + "' && '" + AUVDIVE_BINARY + "' run nan.yaml --quiet --out out 2>&1";
  std::string output;
  FILE* p = popen(cmd.c_str(), "r");
  ASSERT_NE(p, nullptr);
  char buf[4096];
  size_t n;
  while ((n = fread(buf, 1, sizeof buf, p)) > 0) output.append(buf, n);
  const int raw = pclose(p);
  ASSERT_TRUE(WIFEXITED(raw));
  EXPECT_EQ(WEXITSTATUS(raw), 2) << output;
  EXPECT_NE(output.find("nan_vehicle.xml"), std::string::npos) << output;
  EXPECT_NE(output.find("water_density"), std::string::npos) << output;
  EXPECT_FALSE(std::filesystem::exists(dir / "MUJOCO_LOG.TXT")) << output;
  EXPECT_EQ(output.find("WARNING: XML contains a 'NaN'"), std::string::npos) << output;
}

}  // namespace
}  // namespace auvdive
