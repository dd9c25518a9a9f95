// ROSO + PC-NMOL against the MuJoCo DOLPHIN (the main job's scenario):
// the acceptance figures of the MuJoCo plant, and byte-reproducible logs
// when two runs share the process on two threads.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>

#include "src/sim/run.h"
#include "src/sim/scenario.h"

namespace auvdive {
namespace {

namespace fs = std::filesystem;

const std::string kScenario =
    std::string(AUVDIVE_SOURCE_DIR) + "/scenarios/dolphin_sea_state_3.yaml";

Scenario main_job(const std::vector<Override>& sets) {
  return load_scenario(kScenario, sets);
}

std::string read_file(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream os;
  os << in.rdbuf();
  return os.str();
}

RunOutcome run_quiet(const Scenario& s, const std::string& out_dir = "") {
  RunOptions opt;
  opt.out_dir = out_dir;
  opt.quiet = true;
  opt.figures = false;
  return execute_run(s, opt);
}

// Calm water, the scenario's sensor noise: the dive from the surface
// settles into the 5 cm band by 40 s and stays there, the pitch never
// leaves +-5 deg, and no constraint is broken.
TEST(MujocoClosedLoop, CalmWaterSettlesWithin5cmBy40sInsideThePitchBound) {
  const Scenario s = main_job({{"waves.spectrum", "none"}});
  const RunOutcome r = run_quiet(s);
  ASSERT_TRUE(r.ok) << r.status;
  ASSERT_EQ(r.loop.rows.size(), 1001u);
  for (const LogRow& row : r.loop.rows) {
    EXPECT_LT(std::abs(row.x[kPitch]), s.constraints.outputs.pitch_limit) << "t = " << row.t;
    if (row.t >= 40.0) {
      EXPECT_NEAR(row.x[kDepth], 3.5, 0.05) << "t = " << row.t;
    }
  }
  EXPECT_LE(r.metrics.settling_time, 40.0);
  EXPECT_EQ(r.metrics.constraint_violations, 0);
}

// The paper's sea: the run completes; the elevators stay inside their
// deflection and rate limits (the physics' servos and slew limiter, not
// only the controller's plan), and the vehicle neither broaches nor
// passes 5 m. The depth error is the finding README reports (a quarter
// metre: the elevators' heave force is below the waves'); the bound here
// says it stays of that size.
TEST(MujocoClosedLoop, SeaState3CompletesWithTheElevatorsInsideTheirLimits) {
  const Scenario s = main_job({});
  const RunOutcome r = run_quiet(s);
  ASSERT_TRUE(r.ok) << r.status;
  ASSERT_EQ(r.loop.rows.size(), 1001u);
  EXPECT_LE(r.metrics.max_abs_bow, s.constraints.actuator.bow_limit + 1e-9);
  EXPECT_LE(r.metrics.max_abs_stern, s.constraints.actuator.stern_limit + 1e-9);
  EXPECT_EQ(r.metrics.violations_fins, 0);
  EXPECT_EQ(r.metrics.violations_rate, 0);
  EXPECT_LE(r.metrics.max_abs_bow_rate, s.constraints.actuator.rate_limit * 1.001);
  EXPECT_LE(r.metrics.max_abs_stern_rate, s.constraints.actuator.rate_limit * 1.001);
  EXPECT_EQ(r.metrics.violations_depth, 0);
  EXPECT_GT(r.metrics.depth_rmse_settled, 0.05);  // the waves are felt
  EXPECT_LT(r.metrics.depth_rmse_settled, 0.5);
}

// Two runs on two threads (one process-wide MuJoCo passive callback) write
// the same log.csv bytes as the same two runs one after the other.
TEST(MujocoClosedLoop, TwoThreadsWriteTheSameBytesAsOneAfterTheOther) {
  const Scenario a = main_job({{"duration", "20"}});
  const Scenario b = main_job({{"duration", "20"},
                               {"seed", "7"},
                               {"waves.seed", "8"},
                               {"waves.encounter_angle_deg", "180"}});
  const fs::path root = fs::temp_directory_path() / "auvdive_mujoco_threads_test";
  fs::remove_all(root);
  const fs::path sa = root / "serial_a", sb = root / "serial_b";
  const fs::path pa = root / "parallel_a", pb = root / "parallel_b";
  ASSERT_TRUE(run_quiet(a, sa.string()).ok);
  ASSERT_TRUE(run_quiet(b, sb.string()).ok);
  bool ok_a = false, ok_b = false;
  std::thread ta([&] { ok_a = run_quiet(a, pa.string()).ok; });
  std::thread tb([&] { ok_b = run_quiet(b, pb.string()).ok; });
  ta.join();
  tb.join();
  ASSERT_TRUE(ok_a && ok_b);
  const std::string log_sa = read_file(sa / "log.csv"), log_sb = read_file(sb / "log.csv");
  ASSERT_GT(log_sa.size(), 1000u);
  EXPECT_EQ(read_file(pa / "log.csv"), log_sa);
  EXPECT_EQ(read_file(pb / "log.csv"), log_sb);
  EXPECT_EQ(read_file(pa / "trajectory.csv"), read_file(sa / "trajectory.csv"));
  EXPECT_NE(log_sa, log_sb);
  fs::remove_all(root);
}

}  // namespace
}  // namespace auvdive
