// The metrics of a 6-DOF plant's log columns (roll, heading_error, rudder
// and the lateral wave loads, named as in Plant::log_columns) against
// closed forms on synthetic logs, and their absence (not null, not zero)
// from summary.json when a run has no such column.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "src/sim/metrics.h"
#include "src/sim/run.h"
#include "src/sim/scenario.h"

namespace auvdive {
namespace {

constexpr double kTs = 0.1;  // the default control period
constexpr double kPi = 3.14159265358979323846;

// Rows at t = 0, 0.1, ..., duration with the plant values f(t) of the
// named columns (depth and the rest at zero).
std::vector<LogRow> plant_rows(double duration, int n_columns,
                               const std::function<void(double t, double* plant)>& f) {
  std::vector<LogRow> rows;
  for (int k = 0; k * kTs <= duration + 1e-9; ++k) {
    LogRow r;
    r.t = k * kTs;
    r.n_plant = n_columns;
    f(r.t, r.plant.data());
    rows.push_back(r);
  }
  return rows;
}

const MetricInfo& info_of(const std::string& key) {
  for (const MetricInfo& m : metric_table()) {
    if (key == m.key) return m;
  }
  throw std::invalid_argument("no metric " + key);
}

const std::vector<std::string> kRollKeys = {"max_abs_roll",         "roll_rms",
                                            "heading_rmse",         "max_abs_rudder",
                                            "max_abs_rudder_rate",  "rudder_travel",
                                            "wave_sway_force_std",  "wave_sway_force_std_settled",
                                            "wave_roll_moment_std", "wave_roll_moment_std_settled",
                                            "wave_yaw_moment_std",  "wave_yaw_moment_std_settled"};

// roll = A sin(w t), period 4 s: the samples every 0.1 s hit the crests, so
// max abs(roll) = A. Over t >= 40 (601 samples, 15 whole periods of 40
// samples and t = 100 where sin is 0) the mean of sin^2 over whole periods
// is 1/2 exactly: roll_rms = A sqrt(300 / 601), the continuous A / sqrt(2)
// for the window's 601 samples. Large roll before 40 s raises the maximum
// but not the RMS.
TEST(RollMetrics, MaxAndRmsOfASineAgainstTheClosedForm) {
  Scenario s;
  s.metrics.steady_start = 40;
  const double A = 0.07, w = 2 * kPi / 4.0;
  // roll is the second column: metrics find columns by name
  const auto rows = plant_rows(100.0, 2, [&](double t, double* p) {
    p[0] = 123.0;  // wave_surge_force
    p[1] = (t < 40 - 1e-9 ? 3.0 : 1.0) * A * std::sin(w * t);
  });
  const Metrics m = compute_metrics(s, rows, {"wave_surge_force", "roll"});
  EXPECT_NEAR(m.max_abs_roll, 3.0 * A, 1e-12);
  EXPECT_NEAR(m.roll_rms, A * std::sqrt(300.0 / 601.0), 1e-12);
  EXPECT_NEAR(m.roll_rms, A / std::sqrt(2.0), 0.001 * A);
  // the other roll metrics need their own columns
  EXPECT_TRUE(std::isnan(m.heading_rmse));
  EXPECT_TRUE(std::isnan(m.max_abs_rudder));
  EXPECT_TRUE(metric_present(info_of("max_abs_roll"), m));
  EXPECT_TRUE(metric_present(info_of("roll_rms"), m));
  EXPECT_FALSE(metric_present(info_of("heading_rmse"), m));
  EXPECT_FALSE(metric_present(info_of("rudder_travel"), m));
}

// heading_error = e0 + B sin(w t) after 40 s, 1 rad before: over the
// window, sum (e0 + B s)^2 = 601 e0^2 + 2 e0 B sum s + B^2 sum s^2 with
// sum s = 0 and sum s^2 = 300, so heading_rmse = sqrt(e0^2 + 300 B^2 / 601).
TEST(RollMetrics, HeadingRmseIsOverTheSettledWindowOnly) {
  Scenario s;
  s.metrics.steady_start = 40;
  const double e0 = 0.02, B = 0.1, w = 2 * kPi / 4.0;
  const auto rows = plant_rows(100.0, 1, [&](double t, double* p) {
    p[0] = t < 40 - 1e-9 ? 1.0 : e0 + B * std::sin(w * t);
  });
  const Metrics m = compute_metrics(s, rows, {"heading_error"});
  EXPECT_NEAR(m.heading_rmse, std::sqrt(e0 * e0 + 300.0 * B * B / 601.0), 1e-12);
  EXPECT_TRUE(std::isnan(m.max_abs_roll));
  // another window: from 0 s the 400 samples at 1 rad count too
  s.metrics.steady_start = 0;
  const double all = std::sqrt((400 * 1.0 + 601 * e0 * e0 + 300.0 * B * B) / 1001.0);
  EXPECT_NEAR(compute_metrics(s, rows, {"heading_error"}).heading_rmse, all, 1e-12);
}

// rudder: a ramp at r = 0.05 rad/s to R = 0.3 rad (t = 6 s), held, then a
// step to -R at t = 50 s: max abs(rudder) = R, travel = R + 2R, the largest
// rate is the step's 2R over one control period.
TEST(RollMetrics, RudderAngleTravelAndRateOfARampAndAStep) {
  Scenario s;
  const double r = 0.05, R = 0.3;
  const auto rows = plant_rows(100.0, 3, [&](double t, double* p) {
    p[0] = 0.0;  // rudder_cmd (not what is measured)
    p[1] = t < 50 - 1e-9 ? std::min(r * t, R) : -R;
    p[2] = 0.0;  // roll
  });
  const Metrics m = compute_metrics(s, rows, {"rudder_cmd", "rudder", "roll"});
  EXPECT_NEAR(m.max_abs_rudder, R, 1e-12);
  EXPECT_NEAR(m.rudder_travel, 3 * R, 1e-12);
  EXPECT_NEAR(m.max_abs_rudder_rate, 2 * R / kTs, 1e-9);
  EXPECT_EQ(m.max_abs_roll, 0.0);  // present and zero: the column is there
  // without the step, the ramp's rate
  const auto ramp = plant_rows(20.0, 1, [&](double t, double* p) { p[0] = std::min(r * t, R); });
  const Metrics mr = compute_metrics(s, ramp, {"rudder"});
  EXPECT_NEAR(mr.max_abs_rudder_rate, r, 1e-9);
  EXPECT_NEAR(mr.rudder_travel, R, 1e-12);
}

// Square waves +-a, a = 2 before steady_start and 1 after: the settled
// window's 601 samples (t = 40 ... 100) are 301 of -a and 300 of +a, of
// mean -a / n, so sum (x - mean)^2 = a^2 (n - 1 / n) and the sample
// standard deviation is a sqrt((n + 1) / n) exactly; the whole run's mixes
// both amplitudes.
TEST(RollMetrics, LateralWaveLoadStatisticsOverTheRunAndTheSettledWindow) {
  Scenario s;
  s.metrics.steady_start = 40;
  const auto rows = plant_rows(100.0, 3, [&](double t, double* p) {
    const int k = static_cast<int>(std::lround(t / kTs));
    const double a = t < 40 - 1e-9 ? 2.0 : 1.0, sign = k % 2 ? 1.0 : -1.0;
    p[0] = 600 * a * sign;
    p[1] = 80 * a * sign;
    p[2] = 130 * a * sign;
  });
  const Metrics m =
      compute_metrics(s, rows, {"wave_sway_force", "wave_roll_moment", "wave_yaw_moment"});
  const double n = 601, ms = (400 * 4.0 + 601 * 1.0) / rows.size();
  EXPECT_NEAR(m.wave_sway_force_std_settled, 600 * std::sqrt((n + 1) / n), 1e-9);
  EXPECT_NEAR(m.wave_roll_moment_std_settled, 80 * std::sqrt((n + 1) / n), 1e-9);
  EXPECT_NEAR(m.wave_yaw_moment_std_settled, 130 * std::sqrt((n + 1) / n), 1e-9);
  EXPECT_NEAR(m.wave_sway_force_std, 600 * std::sqrt(ms), 1.0);
  EXPECT_NEAR(m.wave_roll_moment_std, 80 * std::sqrt(ms), 0.2);
  EXPECT_NEAR(m.wave_yaw_moment_std, 130 * std::sqrt(ms), 0.2);
  EXPECT_TRUE(std::isnan(m.wave_surge_force_std));
}

// summary.json: the metrics of absent columns are not there at all (the
// summaries of the paper plant and the vertical-plane model keep their
// keys); present columns give their keys, a window without samples null.
TEST(RollMetrics, SummaryHasTheKeysOnlyWithTheirColumns) {
  Scenario s;
  s.metrics.steady_start = 40;
  LoopResult loop;
  const auto none = plant_rows(100.0, 0, [](double, double*) {});
  const nlohmann::json j0 = make_summary(s, loop, compute_metrics(s, none));
  for (const std::string& key : kRollKeys) EXPECT_FALSE(j0.contains(key)) << key;
  EXPECT_TRUE(j0.contains("wave_surge_force_std"));  // null, as before
  EXPECT_TRUE(j0["wave_surge_force_std"].is_null());

  const auto rows = plant_rows(30.0, 2, [](double t, double* p) {
    p[0] = 0.1 * std::sin(t);
    p[1] = 0.2;
  });
  const Metrics m = compute_metrics(s, rows, {"roll", "heading_error"});
  const nlohmann::json j = make_summary(s, loop, m);
  ASSERT_TRUE(j.contains("max_abs_roll"));
  EXPECT_EQ(j["max_abs_roll"].get<double>(), m.max_abs_roll);
  EXPECT_GT(m.max_abs_roll, 0.099);
  // a 30 s run has no samples after 40 s: the key is there, null
  ASSERT_TRUE(j.contains("roll_rms"));
  EXPECT_TRUE(j["roll_rms"].is_null());
  ASSERT_TRUE(j.contains("heading_rmse"));
  EXPECT_TRUE(j["heading_rmse"].is_null());
  EXPECT_FALSE(j.contains("max_abs_rudder"));
  EXPECT_FALSE(j.contains("wave_sway_force_std"));
}

// A run of the vertical-plane MuJoCo model: its one plant column reaches
// the metrics (the wave surge force), and none of the 6-DOF keys is in its
// summary.
TEST(RollMetrics, AVerticalPlaneMujocoRunHasNoneOfTheKeys) {
  const Scenario s = load_scenario(
      std::string(AUVDIVE_SOURCE_DIR) + "/scenarios/dolphin_sea_state_3.yaml", {{"duration", "2"}});
  RunOptions opt;
  opt.quiet = true;
  opt.figures = false;
  const RunOutcome r = execute_run(s, opt);
  ASSERT_TRUE(r.ok) << r.status;
  EXPECT_EQ(r.loop.plant_columns, std::vector<std::string>{"wave_surge_force"});
  EXPECT_EQ(r.metrics.plant_columns, r.loop.plant_columns);
  for (const std::string& key : kRollKeys) EXPECT_FALSE(r.summary.contains(key)) << key;
  ASSERT_TRUE(r.summary.contains("wave_surge_force_std"));
  EXPECT_TRUE(r.summary["wave_surge_force_std"].is_number());
}

}  // namespace
}  // namespace auvdive
