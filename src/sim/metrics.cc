#include "src/sim/metrics.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace auvdive {

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::sort(v.begin(), v.end());
  const double pos = q * (v.size() - 1);
  const size_t i = static_cast<size_t>(std::floor(pos));
  if (i + 1 >= v.size()) return v.back();
  return v[i] + (pos - i) * (v[i + 1] - v[i]);
}

namespace {

double rms(double sum_sq, int n) {
  return n > 0 ? std::sqrt(sum_sq / n) : std::numeric_limits<double>::quiet_NaN();
}

double stddev(const std::vector<double>& v) {
  if (v.size() < 2) return 0.0;
  double mean = 0;
  for (double x : v) mean += x;
  mean /= v.size();
  double ss = 0;
  for (double x : v) ss += (x - mean) * (x - mean);
  return std::sqrt(ss / (v.size() - 1));
}

// The index of plant log column `name` among the run's, -1 if absent.
int column_index(const std::vector<std::string>& columns, const char* name) {
  const auto it = std::find(columns.begin(), columns.end(), name);
  return it == columns.end() ? -1 : static_cast<int>(it - columns.begin());
}

// Row r's value of plant column c (NaN if the row has fewer plant values).
double plant_value(const LogRow& r, int c) {
  return c >= 0 && c < r.n_plant ? r.plant[c] : std::numeric_limits<double>::quiet_NaN();
}

// The whole run's and the settled window's standard deviation of plant
// column `name` (NaN without the column or without rows in the window).
void column_std(const Scenario& s, const std::vector<LogRow>& rows,
                const std::vector<std::string>& columns, const char* name, double* all,
                double* settled) {
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  *all = *settled = kNaN;
  const int c = column_index(columns, name);
  if (c < 0) return;
  std::vector<double> v, vs;
  for (const LogRow& r : rows) {
    if (c >= r.n_plant) continue;
    v.push_back(r.plant[c]);
    if (r.t >= s.metrics.steady_start - 1e-9) vs.push_back(r.plant[c]);
  }
  if (!v.empty()) *all = stddev(v);
  if (!vs.empty()) *settled = stddev(vs);
}

// The metrics of the plant's own log columns (Metrics' roll, heading,
// rudder and wave-load fields), each only when its column is there.
void plant_column_metrics(const Scenario& s, const std::vector<LogRow>& rows, Metrics* m) {
  const std::vector<std::string>& cols = m->plant_columns;
  column_std(s, rows, cols, "wave_surge_force", &m->wave_surge_force_std,
             &m->wave_surge_force_std_settled);
  column_std(s, rows, cols, "wave_sway_force", &m->wave_sway_force_std,
             &m->wave_sway_force_std_settled);
  column_std(s, rows, cols, "wave_roll_moment", &m->wave_roll_moment_std,
             &m->wave_roll_moment_std_settled);
  column_std(s, rows, cols, "wave_yaw_moment", &m->wave_yaw_moment_std,
             &m->wave_yaw_moment_std_settled);
  const int roll = column_index(cols, "roll");
  const int heading = column_index(cols, "heading_error");
  const int rudder = column_index(cols, "rudder");
  double ss_roll = 0, ss_heading = 0;
  int n_settled = 0;
  if (roll >= 0) m->max_abs_roll = 0;
  if (rudder >= 0) m->max_abs_rudder = m->max_abs_rudder_rate = m->rudder_travel = 0;
  const double Ts = s.controller.period();
  for (size_t k = 0; k < rows.size(); ++k) {
    const LogRow& r = rows[k];
    const bool settled = r.t >= s.metrics.steady_start - 1e-9;
    n_settled += settled;
    if (roll >= 0) {
      const double phi = plant_value(r, roll);
      m->max_abs_roll = std::max(m->max_abs_roll, std::abs(phi));
      if (settled) ss_roll += phi * phi;
    }
    if (heading >= 0 && settled) ss_heading += std::pow(plant_value(r, heading), 2);
    if (rudder >= 0) {
      const double delta = plant_value(r, rudder);
      m->max_abs_rudder = std::max(m->max_abs_rudder, std::abs(delta));
      if (k > 0) {
        const double d = delta - plant_value(rows[k - 1], rudder);
        m->rudder_travel += std::abs(d);
        m->max_abs_rudder_rate = std::max(m->max_abs_rudder_rate, std::abs(d) / Ts);
      }
    }
  }
  if (roll >= 0) m->roll_rms = rms(ss_roll, n_settled);
  if (heading >= 0) m->heading_rmse = rms(ss_heading, n_settled);
}

}  // namespace

Metrics compute_metrics(const Scenario& s, const std::vector<LogRow>& rows,
                        const std::vector<std::string>& plant_columns) {
  Metrics m;
  m.plant_columns = plant_columns;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  if (rows.empty()) {
    m.settling_time = nan;
    m.depth_rmse_settled = nan;
    return m;
  }
  m.simulated_time = rows.back().t;
  const double Ts = s.controller.period();
  const ActuatorLimits& a = s.constraints.actuator;
  const OutputLimits& c = s.constraints.outputs;
  // Tolerances of the elevator checks, relative to the limit. On the
  // MuJoCo plant the sampled angle is a servo's, whose inertia couples to
  // the hull's pitch acceleration and moves it off its slew-limited and
  // saturated reference by up to about 3e-4 of the rate limit
  // (models/dolphin_mk2.xml, kp 2000): within 0.1 % of a limit is at the
  // limit. The paper plant's slew limiter and saturation are exact.
  const double fin_tol = 1e-3, rate_tol = 1e-3;

  // depth tracking
  const double ref_final = rows.back().ref[0];
  const double step_dir = ref_final >= rows.front().x[kDepth] ? 1.0 : -1.0;
  double ss_all = 0, ss_settled = 0, ss_pitch = 0;
  int n_settled = 0;
  double last_outside = -1.0;
  bool ever_outside = false;
  for (size_t k = 0; k < rows.size(); ++k) {
    const LogRow& r = rows[k];
    const double e = r.x[kDepth] - r.ref[0];
    if (k + 1 < rows.size()) m.depth_iae += std::abs(e) * Ts;
    ss_all += e * e;
    ss_pitch += (r.x[kPitch] - r.ref[1]) * (r.x[kPitch] - r.ref[1]);
    if (r.t >= s.metrics.steady_start - 1e-9) {
      ss_settled += e * e;
      ++n_settled;
    }
    if (std::abs(e) > s.metrics.settling_band) {
      ever_outside = true;
      last_outside = r.t;
    }
    m.depth_overshoot = std::max(m.depth_overshoot, step_dir * (r.x[kDepth] - ref_final));
    m.max_abs_pitch = std::max(m.max_abs_pitch, std::abs(r.x[kPitch]));
    m.max_abs_bow = std::max(m.max_abs_bow, std::abs(r.fins[kBow]));
    m.max_abs_stern = std::max(m.max_abs_stern, std::abs(r.fins[kStern]));
  }
  const int n = static_cast<int>(rows.size());
  m.depth_rmse = rms(ss_all, n);
  m.pitch_rmse = rms(ss_pitch, n);
  m.depth_rmse_settled = rms(ss_settled, n_settled);
  if (!ever_outside) {
    m.settling_time = 0.0;
  } else if (last_outside >= rows.back().t - 1e-9) {
    m.settling_time = nan;
  } else {
    m.settling_time = last_outside + Ts;
  }
  // the overshoot is past the final reference only when the run crossed it
  // after approaching from the other side
  if (m.depth_overshoot < 0) m.depth_overshoot = 0;

  // elevators (rates, travel, constraint violations), observers, solver
  double ss_bow_rate = 0, ss_stern_rate = 0;
  double ss_w = 0, ss_q = 0, ss_cw = 0, ss_cq = 0;
  std::vector<double> times, Z, M;
  times.reserve(rows.size());
  for (size_t k = 0; k < rows.size(); ++k) {
    const LogRow& r = rows[k];
    bool fins_bad = std::abs(r.fins[kBow]) > a.bow_limit * (1 + fin_tol) + 1e-9 ||
                    std::abs(r.fins[kStern]) > a.stern_limit * (1 + fin_tol) + 1e-9;
    bool rate_bad = false;
    if (k > 0) {
      const Vector2 rate = (r.fins - rows[k - 1].fins) / Ts;
      m.max_abs_bow_rate = std::max(m.max_abs_bow_rate, std::abs(rate[kBow]));
      m.max_abs_stern_rate = std::max(m.max_abs_stern_rate, std::abs(rate[kStern]));
      m.bow_travel += std::abs(r.fins[kBow] - rows[k - 1].fins[kBow]);
      m.stern_travel += std::abs(r.fins[kStern] - rows[k - 1].fins[kStern]);
      ss_bow_rate += rate[kBow] * rate[kBow];
      ss_stern_rate += rate[kStern] * rate[kStern];
      rate_bad = rate.cwiseAbs().maxCoeff() > a.rate_limit * (1 + rate_tol) + 1e-9;
    }
    const bool pitch_bad = std::abs(r.x[kPitch]) > c.pitch_limit;
    const bool depth_bad = r.x[kDepth] < c.depth_min || r.x[kDepth] > c.depth_max;
    // the start at the surface (depth 0 with depth_min 0) is where the run
    // begins, not a violation the controller could avoid
    const bool start_on_bound = k == 0 && r.x[kDepth] == c.depth_min;
    m.violations_fins += fins_bad;
    m.violations_rate += rate_bad;
    m.violations_pitch += pitch_bad;
    m.violations_depth += depth_bad && !start_on_bound;
    m.constraint_violations += fins_bad || rate_bad || pitch_bad || (depth_bad && !start_on_bound);
    ss_w += std::pow(r.x_hat[kHeaveVel] - r.x[kHeaveVel], 2);
    ss_q += std::pow(r.x_hat[kPitchRate] - r.x[kPitchRate], 2);
    ss_cw += std::pow(r.x_cmp[kHeaveVel] - r.x[kHeaveVel], 2);
    ss_cq += std::pow(r.x_cmp[kPitchRate] - r.x[kPitchRate], 2);
    times.push_back(r.solve_time_us);
    Z.push_back(r.wave[0]);
    M.push_back(r.wave[1]);
    ++m.status_counts[solve_status_name(r.status)];
    if (r.status != SolveStatus::kOptimal && r.status != SolveStatus::kUnconstrained &&
        r.status != SolveStatus::kExternal) {
      ++m.non_optimal_solves;
    }
  }
  m.bow_rate_rms = rms(ss_bow_rate, n - 1);
  m.stern_rate_rms = rms(ss_stern_rate, n - 1);
  m.observer_rmse_heave_vel = rms(ss_w, n);
  m.observer_rmse_pitch_rate = rms(ss_q, n);
  m.compare_rmse_heave_vel = rms(ss_cw, n);
  m.compare_rmse_pitch_rate = rms(ss_cq, n);
  m.solve_time_us_median = quantile(times, 0.5);
  m.solve_time_us_p99 = quantile(times, 0.99);
  m.wave_heave_force_std = stddev(Z);
  m.wave_pitch_moment_std = stddev(M);
  {
    std::vector<double> Zs, Ms;
    for (const LogRow& r : rows) {
      if (r.t >= s.metrics.steady_start - 1e-9) {
        Zs.push_back(r.wave[0]);
        Ms.push_back(r.wave[1]);
      }
    }
    constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
    m.wave_heave_force_std_settled = Zs.empty() ? kNaN : stddev(Zs);
    m.wave_pitch_moment_std_settled = Ms.empty() ? kNaN : stddev(Ms);
  }
  plant_column_metrics(s, rows, &m);
  return m;
}

void set_wall_time(Metrics* m, double wall_time_s) {
  m->wall_time_s = wall_time_s;
  m->realtime_factor =
      wall_time_s > 0 ? m->simulated_time / wall_time_s : std::numeric_limits<double>::quiet_NaN();
}

const std::vector<MetricInfo>& metric_table() {
  using M = Metrics;
  static const std::vector<MetricInfo> table = {
      {"depth_iae", "m s", true, true, "max_depth_iae", "sum of abs(z - z_ref) Ts over the run",
       &M::depth_iae},
      {"depth_rmse", "m", true, true, "max_depth_rmse", "RMS of z - z_ref over the run",
       &M::depth_rmse},
      {"depth_rmse_settled", "m", true, true, "max_depth_rmse_settled",
       "RMS of z - z_ref over t >= `metrics.steady_start` (40 s by default)",
       &M::depth_rmse_settled},
      {"pitch_rmse", "rad", true, true, "max_pitch_rmse_deg",
       "RMS of theta - theta_ref over the run", &M::pitch_rmse},
      {"settling_time", "s", true, true, "max_settling_time",
       "the first time after which abs(z - z_ref) stays within `metrics.settling_band` (5 cm) "
       "to the end; `null` if it never does",
       &M::settling_time},
      {"depth_overshoot", "m", true, true, "max_depth_overshoot",
       "the largest excursion past the final depth reference in the direction of the step",
       &M::depth_overshoot},
      {"max_abs_pitch", "rad", true, true, "max_abs_pitch_deg", "largest abs(pitch)",
       &M::max_abs_pitch},
      {"max_abs_bow", "rad", true, true, "max_abs_bow_deg",
       "largest abs(bow elevator angle), the angle applied", &M::max_abs_bow},
      {"max_abs_stern", "rad", true, true, "max_abs_stern_deg",
       "largest abs(stern elevator angle), the angle applied", &M::max_abs_stern},
      {"max_abs_bow_rate", "rad/s", true, true, "max_abs_bow_rate_deg_s",
       "largest bow elevator rate, by differences over a control period", &M::max_abs_bow_rate},
      {"max_abs_stern_rate", "rad/s", true, true, "max_abs_stern_rate_deg_s",
       "largest stern elevator rate, by differences over a control period", &M::max_abs_stern_rate},
      {"bow_travel", "rad", true, true, "", "total bow elevator travel", &M::bow_travel},
      {"stern_travel", "rad", true, true, "", "total stern elevator travel", &M::stern_travel},
      {"bow_rate_rms", "rad/s", true, true, "", "RMS bow elevator rate", &M::bow_rate_rms},
      {"stern_rate_rms", "rad/s", true, true, "", "RMS stern elevator rate", &M::stern_rate_rms},
      {"max_abs_roll", "rad", true, true, "max_abs_roll_deg",
       "largest abs(roll) (log column `roll`, SNAME starboard down +; 6-DOF plants only, absent "
       "otherwise)",
       &M::max_abs_roll, nullptr, "roll"},
      {"roll_rms", "rad", true, true, "max_roll_rms_deg",
       "RMS of roll over t >= `metrics.steady_start` (6-DOF plants only, absent otherwise)",
       &M::roll_rms, nullptr, "roll"},
      {"heading_rmse", "rad", true, true, "max_heading_rmse_deg",
       "RMS of the heading error psi - psi_ref (log column `heading_error`, wrapped to (-pi, "
       "pi]) over t >= `metrics.steady_start` (6-DOF plants only, absent otherwise)",
       &M::heading_rmse, nullptr, "heading_error"},
      {"max_abs_rudder", "rad", true, true, "max_abs_rudder_deg",
       "largest abs(rudder angle), the angle applied (log column `rudder`; 6-DOF plants only, "
       "absent otherwise)",
       &M::max_abs_rudder, nullptr, "rudder"},
      {"max_abs_rudder_rate", "rad/s", true, true, "max_abs_rudder_rate_deg_s",
       "largest rudder rate, by differences over a control period (6-DOF plants only, absent "
       "otherwise)",
       &M::max_abs_rudder_rate, nullptr, "rudder"},
      {"rudder_travel", "rad", true, true, "",
       "total rudder travel (6-DOF plants only, absent otherwise)", &M::rudder_travel, nullptr,
       "rudder"},
      {"constraint_violations", "", true, true, "max_constraint_violations",
       "control periods in which any constraint is broken: an elevator beyond its limit, a rate "
       "beyond the rate limit (angles and rates by more than 0.1 % of their limits: the MuJoCo "
       "elevators are servos whose inertia couples to the hull's pitch acceleration), abs(pitch) "
       "beyond the pitch limit, depth outside (depth_min, depth_max); the start on the surface "
       "bound is not counted",
       nullptr, &M::constraint_violations},
      {"violations.fins", "", true, false, "max_fin_violations",
       "control periods with an elevator beyond its limit", nullptr, &M::violations_fins},
      {"violations.rate", "", true, false, "max_rate_violations",
       "control periods with an elevator rate beyond the rate limit", nullptr, &M::violations_rate},
      {"violations.pitch", "", true, false, "max_pitch_violations",
       "control periods with abs(pitch) beyond the pitch limit", nullptr, &M::violations_pitch},
      {"violations.depth", "", true, false, "max_depth_violations",
       "control periods with the depth outside (depth_min, depth_max)", nullptr,
       &M::violations_depth},
      {"non_optimal_solves", "", true, true, "max_non_optimal_solves",
       "samples whose solver status is not `optimal`, `unconstrained` or `external` "
       "(`qp_status_counts` counts each status)",
       nullptr, &M::non_optimal_solves},
      {"observer_rmse_heave_vel", "m/s", true, true, "max_observer_rmse_heave_vel",
       "RMS heave velocity estimation error (0 for the `truth` observer)",
       &M::observer_rmse_heave_vel},
      {"observer_rmse_pitch_rate", "rad/s", true, true, "max_observer_rmse_pitch_rate",
       "RMS pitch rate estimation error (0 for the `truth` observer)",
       &M::observer_rmse_pitch_rate},
      {"wave_heave_force_std", "N", true, true, "", "standard deviation of the wave heave force",
       &M::wave_heave_force_std},
      {"wave_pitch_moment_std", "N m", true, true, "",
       "standard deviation of the wave pitch moment", &M::wave_pitch_moment_std},
      {"wave_heave_force_std_settled", "N", true, false, "",
       "standard deviation of the wave heave force over t >= `metrics.steady_start`",
       &M::wave_heave_force_std_settled},
      {"wave_pitch_moment_std_settled", "N m", true, false, "",
       "standard deviation of the wave pitch moment over t >= `metrics.steady_start`",
       &M::wave_pitch_moment_std_settled},
      {"wave_surge_force_std", "N", true, false, "",
       "standard deviation of the wave surge force (log column `wave_surge_force`; MuJoCo "
       "plant only, null otherwise)",
       &M::wave_surge_force_std},
      {"wave_surge_force_std_settled", "N", true, false, "",
       "standard deviation of the wave surge force over t >= `metrics.steady_start` (MuJoCo "
       "plant only, null otherwise)",
       &M::wave_surge_force_std_settled},
      {"wave_sway_force_std", "N", true, false, "",
       "standard deviation of the wave sway force (log column `wave_sway_force`, body y, "
       "starboard +; 6-DOF plants only, absent otherwise)",
       &M::wave_sway_force_std, nullptr, "wave_sway_force"},
      {"wave_sway_force_std_settled", "N", true, false, "",
       "standard deviation of the wave sway force over t >= `metrics.steady_start` (6-DOF "
       "plants only, absent otherwise)",
       &M::wave_sway_force_std_settled, nullptr, "wave_sway_force"},
      {"wave_roll_moment_std", "N m", true, false, "",
       "standard deviation of the wave roll moment (log column `wave_roll_moment`; 6-DOF plants "
       "only, absent "
       "otherwise)",
       &M::wave_roll_moment_std, nullptr, "wave_roll_moment"},
      {"wave_roll_moment_std_settled", "N m", true, false, "",
       "standard deviation of the wave roll moment over t >= `metrics.steady_start` (6-DOF "
       "plants only, absent otherwise)",
       &M::wave_roll_moment_std_settled, nullptr, "wave_roll_moment"},
      {"wave_yaw_moment_std", "N m", true, false, "",
       "standard deviation of the wave yaw moment (log column `wave_yaw_moment`; 6-DOF plants "
       "only, absent "
       "otherwise)",
       &M::wave_yaw_moment_std, nullptr, "wave_yaw_moment"},
      {"wave_yaw_moment_std_settled", "N m", true, false, "",
       "standard deviation of the wave yaw moment over t >= `metrics.steady_start` (6-DOF "
       "plants only, absent otherwise)",
       &M::wave_yaw_moment_std_settled, nullptr, "wave_yaw_moment"},
      {"simulated_time", "s", true, true, "", "time of the last sample", &M::simulated_time},
      {"solve_time_us_median", "us", false, false, "",
       "median wall-clock time of the controller step", &M::solve_time_us_median},
      {"solve_time_us_p99", "us", false, false, "",
       "99th percentile wall-clock time of the controller step", &M::solve_time_us_p99},
      {"wall_time_s", "s", false, false, "", "wall-clock time of the loop", &M::wall_time_s},
      {"realtime_factor", "", false, false, "", "simulated time over wall-clock time",
       &M::realtime_factor},
  };
  return table;
}

bool metric_present(const MetricInfo& info, const Metrics& m) {
  return info.column == nullptr || std::find(m.plant_columns.begin(), m.plant_columns.end(),
                                             info.column) != m.plant_columns.end();
}

double metric_value(const MetricInfo& info, const Metrics& m) {
  return info.real ? m.*info.real : static_cast<double>(m.*info.count);
}

std::string metrics_markdown_table() {
  std::string out = "| key | unit | definition |\n|---|---|---|\n";
  for (const MetricInfo& info : metric_table()) {
    out += std::string("| `") + info.key + "` | " + (info.unit[0] ? info.unit : "count") + " | " +
           info.definition + (info.reproducible ? "" : " (not reproducible: wall clock)") + " |\n";
  }
  return out;
}

}  // namespace auvdive
