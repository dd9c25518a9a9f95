// The figures of merit of one run, computed from its log rows. Their
// names, units and definitions are in one table, metric_table(), which
// drives summary.json, a sweep's runs.jsonl and summary.csv, the sweep pass
// criteria, and README.md's Metrics table (a test keeps README in step).
#pragma once

#include <limits>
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
  // Roll, heading and rudder, from the plant log columns `roll`,
  // `heading_error` and `rudder` of a 6-DOF plant (radians, SNAME), and the
  // lateral wave loads from `wave_sway_force`, `wave_roll_moment` and
  // `wave_yaw_moment`: NaN, and absent from summary.json (metric_present),
  // when the run has no such column. The _rms and _rmse ones and the
  // _settled ones are over t >= metrics.steady_start.
  double max_abs_roll = std::numeric_limits<double>::quiet_NaN();
  double roll_rms = std::numeric_limits<double>::quiet_NaN();
  double heading_rmse = std::numeric_limits<double>::quiet_NaN();
  double max_abs_rudder = std::numeric_limits<double>::quiet_NaN();
  double max_abs_rudder_rate = std::numeric_limits<double>::quiet_NaN();
  double rudder_travel = std::numeric_limits<double>::quiet_NaN();
  double wave_sway_force_std = std::numeric_limits<double>::quiet_NaN();
  double wave_sway_force_std_settled = std::numeric_limits<double>::quiet_NaN();
  double wave_roll_moment_std = std::numeric_limits<double>::quiet_NaN();
  double wave_roll_moment_std_settled = std::numeric_limits<double>::quiet_NaN();
  double wave_yaw_moment_std = std::numeric_limits<double>::quiet_NaN();
  double wave_yaw_moment_std_settled = std::numeric_limits<double>::quiet_NaN();
  // The names of the run's plant log columns (LoopResult::plant_columns).
  std::vector<std::string> plant_columns;
  double wall_time_s = 0;      // set by set_wall_time
  double realtime_factor = 0;  // simulated over wall time
};

// plant_columns names the rows' plant values (LoopResult::plant_columns);
// the metrics of a plant column (MetricInfo::column) are computed only when
// it is among them.
Metrics compute_metrics(const Scenario& s, const std::vector<LogRow>& rows,
                        const std::vector<std::string>& plant_columns = {});
// Sets wall_time_s and realtime_factor.
void set_wall_time(Metrics* m, double wall_time_s);

// One metric: its summary.json key ("violations.fins" nests), SI unit (""
// for a count), whether the same scenario and seed give the same value on
// any machine (false: wall clock), whether it is a column of a sweep's
// summary.csv (a metric of a plant column: when a run of the sweep has it), its sweep pass
// criterion ("" for none; _deg criteria take degrees), what it is, where it lives in Metrics, and
// the plant log column it is computed from when the run must have that column for the metric to
// exist (nullptr: every run has it).
struct MetricInfo {
  const char* key;
  const char* unit;
  bool reproducible;
  bool csv;
  const char* criterion;
  const char* definition;
  double Metrics::*real = nullptr;
  int Metrics::*count = nullptr;
  const char* column = nullptr;
};
const std::vector<MetricInfo>& metric_table();
// False when the metric needs a plant log column the run did not have: it
// is then left out of summary.json and a sweep's records (not null, not 0).
bool metric_present(const MetricInfo& info, const Metrics& m);
double metric_value(const MetricInfo& info, const Metrics& m);
// README.md's Metrics table, one row per metric.
std::string metrics_markdown_table();

// The q-th quantile (0..1) of values by linear interpolation; NaN if empty.
double quantile(std::vector<double> values, double q);

}  // namespace auvdive
