// End-to-end test of `auvdive compare`.
#include <gtest/gtest.h>

#include "tests/app/cli_test.h"

namespace auvdive {
namespace {

using testing::read_file;
using testing::run_auvdive;
using testing::temp_dir;

TEST(CompareCommand, OverlaysRunsAndTabulatesTheirMetrics) {
  const auto dir = temp_dir("compare");
  const auto a = dir / "pid", b = dir / "pcnmol", out = dir / "cmp";
  ASSERT_EQ(run_auvdive("run scenarios/paper_depth_keeping.yaml --quiet --set duration=20 "
                        "--set controller.type=pid --out '" +
                        a.string() + "'")
                .status,
            0);
  ASSERT_EQ(run_auvdive("run scenarios/paper_depth_keeping.yaml --quiet --set duration=20 "
                        "--out '" +
                        b.string() + "'")
                .status,
            0);
  const auto r =
      run_auvdive("compare '" + a.string() + "' '" + b.string() + "' --out '" + out.string() + "'");
  ASSERT_EQ(r.status, 0) << r.output;
  for (const char* f : {"fig4_depth_pitch.png", "fig5_elevators.png", "metrics.md"}) {
    EXPECT_TRUE(std::filesystem::exists(out / f)) << f;
  }
  const std::string md = read_file(out / "metrics.md");
  EXPECT_NE(md.find("| pid + roso (pid) | ok |"), std::string::npos) << md;
  EXPECT_NE(md.find("| pc-nmol + roso (pcnmol) | ok |"), std::string::npos) << md;
  EXPECT_NE(md.find("settling time"), std::string::npos);

  const auto bad = run_auvdive("compare '" + (dir / "missing").string() + "'");
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.output.find("not a run directory"), std::string::npos) << bad.output;
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace auvdive
