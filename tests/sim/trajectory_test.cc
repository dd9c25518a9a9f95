// trajectory.csv: the writer's frame schedule, the round trip, and the
// reader's errors.
#include "src/sim/trajectory.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace auvdive {
namespace {

namespace fs = std::filesystem;

std::string temp_path(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / "auvdive_render_tests";
  fs::create_directories(dir);
  return (dir / name).string();
}

void write_text(const std::string& path, const std::string& text) {
  std::ofstream(path) << text;
}

TEST(TrajectoryWriter, RecordsOneRowPerFrameTimeAndReadsBack) {
  const std::string path = temp_path("writer.csv");
  const double dt = 0.001, fps = 30.0, duration = 2.0;
  {
    TrajectoryWriter w(path, fps, 2);
    // the run loop: t = 0, then after every step up to the duration
    const int steps = static_cast<int>(std::lround(duration / dt));
    for (int i = 0; i <= steps; ++i) {
      const double t = i * dt;
      const double q[2] = {1.832 * t, -3.5 + 0.1 * t};
      if (w.due(t)) w.write(t, q, 3.5 - 0.1 * t, 0.01, 0.1, -0.2, 3.5, 0.0);
    }
    w.flush();
    // frames k / 30 for k = 0 .. 60 inclusive (the last at t = 2)
    EXPECT_EQ(w.rows(), 61);
  }
  const Trajectory tr = read_trajectory(path);
  ASSERT_EQ(tr.rows(), 61);
  EXPECT_EQ(tr.nq(), 2);
  for (int k = 0; k < tr.rows(); ++k) {
    // each row is the first step at or after k / fps
    EXPECT_GE(tr.t[k], k / fps - 1e-9);
    EXPECT_LT(tr.t[k], k / fps + dt);
    EXPECT_NEAR(tr.qpos[k][0], 1.832 * tr.t[k], 1e-8);
    EXPECT_NEAR(tr.depth[k], 3.5 - 0.1 * tr.t[k], 1e-8);
  }
  EXPECT_DOUBLE_EQ(tr.bow[5], 0.1);
  EXPECT_DOUBLE_EQ(tr.stern[5], -0.2);
}

TEST(TrajectoryWriter, HeaderNamesEveryColumn) {
  const std::string path = temp_path("header.csv");
  { TrajectoryWriter w(path, 10.0, 3); }
  std::ifstream in(path);
  std::string header;
  std::getline(in, header);
  EXPECT_EQ(header, "t,qpos_0,qpos_1,qpos_2,depth,pitch,bow,stern,depth_ref,pitch_ref");
}

TEST(TrajectoryWriter, LateCallsDoNotBurst) {
  const std::string path = temp_path("late.csv");
  TrajectoryWriter w(path, 10.0, 1);
  const double q = 0;
  ASSERT_TRUE(w.due(0.0));
  w.write(0.0, &q, 0, 0, 0, 0, 0, 0);
  // a coarse step jumps over three frame times: one row, then wait for 0.4
  ASSERT_TRUE(w.due(0.35));
  w.write(0.35, &q, 0, 0, 0, 0, 0, 0);
  EXPECT_FALSE(w.due(0.36));
  EXPECT_TRUE(w.due(0.4));
}

TEST(TrajectoryWriter, RejectsBadArguments) {
  EXPECT_THROW(TrajectoryWriter(temp_path("bad.csv"), 0.0, 2), std::invalid_argument);
  EXPECT_THROW(TrajectoryWriter(temp_path("bad.csv"), 30.0, -1), std::invalid_argument);
  EXPECT_THROW(TrajectoryWriter("/nonexistent_dir/x/trajectory.csv", 30.0, 2), std::runtime_error);
}

TEST(ReadTrajectory, NamesTheFileAndLineOfBadInput) {
  const std::string head = "t,qpos_0,depth,pitch,bow,stern,depth_ref,pitch_ref\n";
  struct Case {
    std::string text, expected;
  };
  const Case cases[] = {
      {"", ":1: empty file"},
      {"t,x,depth\n0,1,2\n", ":1: expected the header"},
      {head, "no rows"},
      {head + "0,1,2,3,4,5,6,7\n0.1,1,2,3\n", ":3: expected 8 fields, found 4"},
      {head + "0,1,2,3,4,5,6,7\n0.1,1,abc,3,4,5,6,7\n", ":3: column depth: 'abc'"},
      {head + "0,1,2,3,4,5,6,7\n0.1,1,nan,3,4,5,6,7\n", ":3: column depth: 'nan'"},
      {head + "0.5,1,2,3,4,5,6,7\n0.2,1,2,3,4,5,6,7\n", ":3: t = 0.2 does not increase"},
  };
  for (const Case& c : cases) {
    const std::string path = temp_path("bad_input.csv");
    write_text(path, c.text);
    try {
      read_trajectory(path);
      ADD_FAILURE() << "no error for: " << c.text;
    } catch (const std::runtime_error& e) {
      EXPECT_THAT(e.what(), testing::HasSubstr(path)) << c.text;
      EXPECT_THAT(e.what(), testing::HasSubstr(c.expected)) << c.text;
    }
  }
  EXPECT_THROW(read_trajectory(temp_path("does_not_exist.csv")), std::runtime_error);
}

}  // namespace
}  // namespace auvdive
