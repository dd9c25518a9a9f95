// The figures of merit of one run, computed from its log rows. Their
// names, units and definitions are in one table, metric_table(), which
// drives summary.json, a sweep's runs.jsonl and summary.csv, the sweep pass
// criteria, and README.md's Metrics table (a test keeps README in step).
#pragma once

#include <map>
#include <string>
#include <vector>

#include "src/sim/closed_loop.h"

namespace auvdive {

struct Metrics {
  double simulated_time = 0;  // [s]
  double depth_iae = 0;
  double depth_rmse = 0;
  double depth_rmse_settled = 0;
  double pitch_rmse = 0;
  double settling_time = 0;
  double depth_overshoot = 0;
  double max_abs_pitch = 0;
  double max_abs_bow = 0;
  double max_abs_stern = 0;
  double max_abs_bow_rate = 0;
  double max_abs_stern_rate = 0;
  double bow_travel = 0;  // sum |d bow| [rad]
  double stern_travel = 0;
  double bow_rate_rms = 0;  // [rad/s]
  double stern_rate_rms = 0;
  int constraint_violations = 0;
  int violations_fins = 0;
  int violations_rate = 0;
  int violations_pitch = 0;
  int violations_depth = 0;
  double observer_rmse_heave_vel = 0;
  double observer_rmse_pitch_rate = 0;
  double compare_rmse_heave_vel = 0;  // NaN without a compare observer
  double compare_rmse_pitch_rate = 0;
  double solve_time_us_median = 0;
  double solve_time_us_p99 = 0;
  int non_optimal_solves = 0;  // status other than optimal or unconstrained
  std::map<std::string, int> status_counts;
  double wave_heave_force_std = 0;
  double wave_pitch_moment_std = 0;
  // The same over the settled window t >= metrics.steady_start, and the
  // MuJoCo plant's wave surge force (its first plant log column; NaN for
  // a plant without one).
  double wave_heave_force_std_settled = 0;
  double wave_pitch_moment_std_settled = 0;
  double wave_surge_force_std = 0;
  double wave_surge_force_std_settled = 0;
  double wall_time_s = 0;      // set by set_wall_time
  double realtime_factor = 0;  // simulated over wall time
};

Metrics compute_metrics(const Scenario& s, const std::vector<LogRow>& rows);
// Sets wall_time_s and realtime_factor.
void set_wall_time(Metrics* m, double wall_time_s);

// One metric: its summary.json key ("violations.fins" nests), SI unit (""
// for a count), whether the same scenario and seed give the same value on
// any machine (false: wall clock), whether it is a column of a sweep's
// summary.csv, its sweep pass criterion ("" for none; _deg criteria take
// degrees), what it is, and where it lives in Metrics.
struct MetricInfo {
  const char* key;
  const char* unit;
  bool reproducible;
  bool csv;
  const char* criterion;
  const char* definition;
  double Metrics::*real = nullptr;
  int Metrics::*count = nullptr;
};
const std::vector<MetricInfo>& metric_table();
double metric_value(const MetricInfo& info, const Metrics& m);
// README.md's Metrics table, one row per metric.
std::string metrics_markdown_table();

// The q-th quantile (0..1) of values by linear interpolation; NaN if empty.
double quantile(std::vector<double> values, double q);

}  // namespace auvdive
