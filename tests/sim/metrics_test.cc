#include "src/sim/metrics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

namespace auvdive {
namespace {

// Rows of a first-order step response z = 3.5 (1 - exp(-t / tau)).
std::vector<LogRow> step_rows(double tau, double duration) {
  std::vector<LogRow> rows;
  for (int k = 0; k * 0.1 <= duration + 1e-9; ++k) {
    LogRow r;
    r.t = k * 0.1;
    r.x[kDepth] = 3.5 * (1 - std::exp(-r.t / tau));
    r.ref = Vector2(3.5, 0);
    rows.push_back(r);
  }
  return rows;
}

TEST(Metrics, StepResponseAgainstClosedForm) {
  Scenario s;
  s.duration = 100;
  const auto rows = step_rows(5.0, 100.0);
  const Metrics m = compute_metrics(s, rows);
  // IAE = int 3.5 exp(-t/tau) = 3.5 tau (rectangle rule, Ts = 0.1: +/- 1 %)
  EXPECT_NEAR(m.depth_iae, 3.5 * 5.0, 0.01 * 17.5 + 0.2);
  // |e| <= 0.05 from t = tau ln(3.5 / 0.05)
  EXPECT_NEAR(m.settling_time, 5.0 * std::log(70.0), 0.1);
  EXPECT_EQ(m.depth_overshoot, 0.0);
  EXPECT_EQ(m.constraint_violations, 0);  // starts on depth_min = 0: not counted
}

TEST(Metrics, ViolationsAndRates) {
  Scenario s;
  auto rows = step_rows(5.0, 10.0);
  rows[20].x[kPitch] = 6.0 * M_PI / 180;   // pitch over 5 deg
  rows[30].fins[kBow] = 1.0 * M_PI / 180;  // 1 deg in one sample: 10 deg/s
  rows[50].x[kDepth] = 5.2;                // below depth_max
  const Metrics m = compute_metrics(s, rows);
  EXPECT_EQ(m.violations_pitch, 1);
  EXPECT_EQ(m.violations_rate, 2);  // up and back down
  EXPECT_EQ(m.violations_depth, 1);
  EXPECT_EQ(m.constraint_violations, 4);
  EXPECT_NEAR(m.max_abs_bow_rate, 10 * M_PI / 180, 1e-12);
  EXPECT_NEAR(m.bow_travel, 2 * M_PI / 180, 1e-12);
  EXPECT_NEAR(m.depth_overshoot, 1.7, 1e-12);
}

TEST(Metrics, WaveLoadStatisticsOverTheWholeRunAndTheSettledWindow) {
  // Loads of amplitude 2 before metrics.steady_start and 1 after (square
  // waves of zero mean): the settled standard deviation is the second
  // amplitude's, the whole run's mixes both. The plant's surge column is
  // counted when the rows carry one, null (NaN) when they do not.
  Scenario s;
  s.metrics.steady_start = 40;
  auto rows = step_rows(5.0, 100.0);
  for (LogRow& r : rows) {
    const int k = static_cast<int>(std::lround(r.t / 0.1));
    const double a = r.t < 40 - 1e-9 ? 2.0 : 1.0, sign = k % 2 ? 1.0 : -1.0;
    r.wave = Vector2(100 * a * sign, 10 * a * sign);
    r.plant[0] = 30 * a * sign;
    r.n_plant = 1;
  }
  const Metrics m = compute_metrics(s, rows, {"wave_surge_force"});
  const double n_settled = 601, n_all = rows.size();  // t = 40.0 ... 100.0
  EXPECT_NEAR(m.wave_heave_force_std_settled, 100 * std::sqrt(n_settled / (n_settled - 1)), 0.01);
  EXPECT_NEAR(m.wave_pitch_moment_std_settled, 10 * std::sqrt(n_settled / (n_settled - 1)), 0.01);
  EXPECT_NEAR(m.wave_surge_force_std_settled, 30 * std::sqrt(n_settled / (n_settled - 1)), 0.01);
  // Whole run: 400 samples of amplitude 2 and 601 of amplitude 1, mean ~0.
  const double ms = (400 * 4.0 + 601 * 1.0) / n_all;
  EXPECT_NEAR(m.wave_heave_force_std, 100 * std::sqrt(ms), 0.5);
  EXPECT_NEAR(m.wave_surge_force_std, 30 * std::sqrt(ms), 0.2);
  // by name, not by position: another first column is not the surge force
  EXPECT_TRUE(std::isnan(compute_metrics(s, rows, {"roll"}).wave_surge_force_std));
  for (LogRow& r : rows) r.n_plant = 0;
  EXPECT_TRUE(std::isnan(compute_metrics(s, rows, {"wave_surge_force"}).wave_surge_force_std));
}

TEST(Metrics, NeverSettledIsNaN) {
  Scenario s;
  const Metrics m = compute_metrics(s, step_rows(100.0, 20.0));
  EXPECT_TRUE(std::isnan(m.settling_time));
}

TEST(Metrics, Quantiles) {
  EXPECT_DOUBLE_EQ(quantile({3, 1, 2}, 0.5), 2.0);
  EXPECT_DOUBLE_EQ(quantile({0, 10}, 0.99), 9.9);
  EXPECT_TRUE(std::isnan(quantile({}, 0.5)));
}

// README's Metrics table is the metric table's text, row for row.
TEST(MetricsTest, ReadmeListsEveryMetricOfTheTable) {
  std::ifstream in(std::string(AUVDIVE_SOURCE_DIR) + "/README.md");
  std::stringstream ss;
  ss << in.rdbuf();
  EXPECT_NE(ss.str().find(metrics_markdown_table()), std::string::npos)
      << "README.md's Metrics table differs from metric_table(); it should read:\n"
      << metrics_markdown_table();
}

// Every metric of the table has a value and a unique key; counts are
// counts and reals are reals.
TEST(MetricsTest, TableCoversTheMetricsOnce) {
  std::set<std::string> keys;
  for (const MetricInfo& m : metric_table()) {
    EXPECT_TRUE(keys.insert(m.key).second) << m.key;
    EXPECT_NE(m.real == nullptr, m.count == nullptr) << m.key;
    if (m.count) {
      EXPECT_STREQ(m.unit, "") << m.key;
    }
  }
  Metrics x;
  x.depth_rmse_settled = 0.25;
  x.violations_pitch = 3;
  for (const MetricInfo& m : metric_table()) {
    if (std::string(m.key) == "depth_rmse_settled") {
      EXPECT_EQ(metric_value(m, x), 0.25);
    }
    if (std::string(m.key) == "violations.pitch") {
      EXPECT_EQ(metric_value(m, x), 3.0);
    }
  }
}

}  // namespace
}  // namespace auvdive
