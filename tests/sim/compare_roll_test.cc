// compare's table and a 6-DOF run's metrics: the roll, heading and rudder
// columns appear when a run's summary has them (in degrees, "n/a" for a run
// without), and the table of runs without them is as before.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "src/sim/compare.h"

namespace auvdive {
namespace {

namespace fs = std::filesystem;

const std::string kHeader =
    "| run | status | depth IAE [m s] | settling time [s] | overshoot [m] | max abs pitch [deg] "
    "| bow travel [deg] | stern travel [deg] | bow rate RMS [deg/s] | stern rate RMS [deg/s] "
    "| solve median [us] | solve p99 [us] |";

// A run directory with a summary (extra: more keys) and a 2-row log.
fs::path make_run(const std::string& name, const std::string& extra) {
  const fs::path dir = fs::temp_directory_path() / "auvdive_compare_roll" / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "summary.json")
      << "{\"status\": \"ok\", \"controller\": \"pid\", \"observer\": \"truth\", "
         "\"depth_iae\": 1.5, \"max_abs_pitch\": 0.05"
      << extra << "}\n";
  std::ofstream(dir / "log.csv") << "t,depth,pitch,depth_ref,pitch_ref,bow,stern\n"
                                 << "0,0,0,3.5,0,0,0\n0.1,0.1,0.01,3.5,0,0.01,-0.01\n";
  return dir;
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

TEST(CompareRoll, TheTableHasRollColumnsOnlyWhenARunHasThem) {
  const fs::path out = fs::temp_directory_path() / "auvdive_compare_roll" / "out";
  const fs::path a = make_run("a", "");
  const fs::path b = make_run("b", "");
  const auto plain = lines_of(compare_runs({a.string(), b.string()}, out.string()).table);
  ASSERT_EQ(plain.size(), 4u);
  EXPECT_EQ(plain[0], kHeader);
  EXPECT_EQ(plain[1], "|---|---|---|---|---|---|---|---|---|---|---|---|");

  // 0.05 rad = 2.86 deg, pi / 90 = 2.00 deg, 0.5236 rad = 30.00 deg
  const fs::path r = make_run("r",
                              ", \"max_abs_roll\": 0.05, \"roll_rms\": null, "
                              "\"heading_rmse\": 0.034906585039886591, "
                              "\"max_abs_rudder\": 0.5235987755982988");
  const auto rolled = lines_of(compare_runs({a.string(), r.string()}, out.string()).table);
  ASSERT_EQ(rolled.size(), 4u);
  std::string header = kHeader;
  header.insert(header.find("| solve median"),
                "| max abs roll [deg] | roll RMS settled [deg] | heading RMSE settled [deg] "
                "| max abs rudder [deg] ");
  EXPECT_EQ(rolled[0], header);
  EXPECT_EQ(rolled[1], "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|");
  // the run without them: n/a; no timing.csv: no solve times either
  EXPECT_EQ(rolled[2],
            "| pid + truth (a) | ok | 1.50 | n/a | n/a | 2.86 | n/a | n/a | n/a | n/a "
            "| n/a | n/a | n/a | n/a | n/a | n/a |");
  EXPECT_EQ(rolled[3],
            "| pid + truth (r) | ok | 1.50 | n/a | n/a | 2.86 | n/a | n/a | n/a | n/a "
            "| 2.86 | n/a | 2.00 | 30.00 | n/a | n/a |");

  // a roll that is not a number is refused naming the file and key
  const fs::path bad = make_run("bad", ", \"max_abs_roll\": \"big\"");
  try {
    compare_runs({bad.string()}, out.string());
    ADD_FAILURE() << "no throw";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("summary.json: max_abs_roll: expected a number or null"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace auvdive
