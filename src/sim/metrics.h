// The figures of merit of one run, computed from its log rows. Definitions
// (also in README.md, "Metrics"):
//
//   depth_iae            sum |z - z_ref| Ts over the run                  [m s]
//   settling_time        first time after which |z - z_ref| stays within the
//                        settling band to the end (NaN if it never does)  [s]
//   depth_rmse_settled   RMS of z - z_ref over t >= metrics.steady_start  [m]
//   depth_overshoot      largest excursion past the final reference, in the
//                        direction of the step (0 if none)               [m]
//   max_abs_*            largest magnitudes of pitch, actual elevator angles
//                        and their rates (finite differences over Ts)
//   constraint_violations  samples where any constraint is broken: |bow|,
//                        |stern| over their limits, an elevator rate over the
//                        rate limit, |pitch| over the pitch limit, depth
//                        outside (depth_min, depth_max)
//   observer_rmse_*      RMS of the estimation error of heave velocity and
//                        pitch rate (0 for the truth observer)
//   solve_time_us_*      median and 99th percentile of controller.step
#pragma once

#include <map>
#include <string>
#include <vector>

#include "src/sim/closed_loop.h"

namespace auvdive {

struct Metrics {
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
};

Metrics compute_metrics(const Scenario& s, const std::vector<LogRow>& rows);

// The q-th quantile (0..1) of values by linear interpolation; NaN if empty.
double quantile(std::vector<double> values, double q);

}  // namespace auvdive
