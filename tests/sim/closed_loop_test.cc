#include "src/sim/closed_loop.h"

#include <gtest/gtest.h>

#include <cmath>

#include "src/sim/components.h"
#include "src/sim/metrics.h"

namespace auvdive {
namespace {

Scenario paper_pid() {
  return parse_scenario("name: t\nplant: {type: paper}\ncontroller: {type: pid}\n", "test.yaml");
}

TEST(ClosedLoop, PidOnThePaperPlantSettlesAndHoldsEveryConstraint) {
  const Scenario s = paper_pid();
  LoopParts parts = make_loop_parts(s, nullptr);
  const LoopResult r = run_closed_loop(s, parts);
  ASSERT_TRUE(r.ok) << r.status;
  ASSERT_EQ(r.rows.size(), 1001u);
  EXPECT_DOUBLE_EQ(r.rows.front().t, 0.0);
  EXPECT_NEAR(r.rows.back().t, 100.0, 1e-9);
  const Metrics m = compute_metrics(s, r.rows);
  EXPECT_EQ(m.constraint_violations, 0);
  EXPECT_LE(m.settling_time, 40.0);
  EXPECT_LT(m.max_abs_pitch, s.constraints.pitch_limit);
  EXPECT_LE(m.max_abs_bow_rate, s.constraints.fin_rate_limit * (1 + 1e-9));
  for (const LogRow& row : r.rows) {
    if (row.t >= 40.0) {
      EXPECT_NEAR(row.x[kDepth], 3.5, 0.05) << "t = " << row.t;
    }
  }
}

TEST(ClosedLoop, SensorNoiseIsSeeded) {
  Scenario s = paper_pid();
  s.duration = 10;
  s.sensors.depth_noise_std = 0.05;
  auto run = [&](std::int64_t seed) {
    s.seed = seed;
    LoopParts parts = make_loop_parts(s, nullptr);
    return run_closed_loop(s, parts).rows;
  };
  const auto a = run(1), b = run(1), c = run(2);
  ASSERT_EQ(a.size(), b.size());
  bool differ = false;
  for (size_t k = 0; k < a.size(); ++k) {
    EXPECT_EQ(a[k].y, b[k].y);
    differ |= a[k].y != c[k].y;
  }
  EXPECT_TRUE(differ);
}

TEST(ClosedLoop, MeasurementDelay) {
  Sensors delayed(0, 0, 2, 1);
  EXPECT_EQ(delayed.measure(Vector4(0, 0, 1, 0))[0], 1.0);  // held until filled
  EXPECT_EQ(delayed.measure(Vector4(0, 0, 2, 0))[0], 1.0);
  EXPECT_EQ(delayed.measure(Vector4(0, 0, 3, 0))[0], 1.0);
  EXPECT_EQ(delayed.measure(Vector4(0, 0, 4, 0))[0], 2.0);
}

}  // namespace
}  // namespace auvdive
