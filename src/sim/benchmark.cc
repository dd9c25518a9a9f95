// The benchmark suite as sweeps, the leaderboard, and the LQG bound.
#include "src/sim/benchmark.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <complex>
#include <cstdio>
#include <filesystem>
#include <map>
#include <set>
#include <sstream>

#include "controllers/dive_model/units.h"
#include "src/ocean/morison.h"
#include "src/physics/mujoco_plant.h"
#include "src/physics/vehicle_params.h"
#include "src/plant/paper_model.h"
#include "src/report/output_file.h"
#include "src/report/plot.h"
#include "src/sim/closed_loop.h"
#include "src/sim/interrupt.h"
#include "src/sim/ocean_setup.h"
#include "src/sim/run.h"
#include "src/sim/run_model.h"

namespace auvdive {
namespace {

namespace fs = std::filesystem;
using nlohmann::ordered_json;

// The shortest text that reads back as v (YAML values, directory names).
std::string number_text(double v) {
  char buf[64];
  for (int digits = 1; digits <= 17; ++digits) {
    std::snprintf(buf, sizeof buf, "%.*g", digits, v);
    if (std::strtod(buf, nullptr) == v) break;
  }
  return buf;
}

std::string depth_dir(const BenchmarkSeaState& sea, const BenchmarkDepth& d) {
  return sea.name + "_d" + number_text(d.depth);
}

// Two-sided 95 % quantile of Student's t with dof degrees of freedom.
double t975(long dof) {
  static const double table[] = {12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306,
                                 2.262,  2.228, 2.201, 2.179, 2.160, 2.145, 2.131, 2.120,
                                 2.110,  2.101, 2.093, 2.086, 2.080, 2.074, 2.069, 2.064,
                                 2.060,  2.056, 2.052, 2.048, 2.045, 2.042};
  if (dof < 1) return NAN;
  if (dof <= 30) return table[dof - 1];
  return 1.96 + 2.4 / static_cast<double>(dof);  // within 0.2 % of the quantile above 30
}

ordered_json number(double v) {
  return std::isfinite(v) ? ordered_json(v) : ordered_json(nullptr);
}

double metric_of(const ordered_json& rec, const std::string& key) {
  const auto m = rec.find("metrics");
  return m == rec.end() ? NAN : sweep_metric(*m, key);
}

bool valid_name(const std::string& n) {
  return !n.empty() && std::all_of(n.begin(), n.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '-' || c == '_';
  });
}

}  // namespace

// ---- the suite ------------------------------------------------------------------

BenchmarkSuite benchmark_suite(bool quick) {
  BenchmarkSuite s;
  s.quick = quick;
  // North Pacific sea-state table (Lee & Bales): the middle of each
  // significant-height band and its most probable modal period
  s.sea_states = {{"ss2", 2, 0.3, 7.5}, {"ss3", 3, 0.88, 7.5}, {"ss4", 4, 1.9, 8.8}};
  s.headings_deg = {0, 45, 90, 135, 180};
  s.depths = {{3.5, 0, 5}, {6.0, 0, 8}};
  if (quick) {
    s.version += "-quick";
    s.sea_states.resize(2);
    s.headings_deg = {45, 135};
    s.depths.resize(1);
    s.seeds = 2;
    s.duration = 30;
    s.steady_start = 10;
  }
  return s;
}

const std::vector<BenchmarkController>& builtin_benchmark_controllers() {
  static const std::vector<BenchmarkController> c = {
      {"pid", {{"controller.type", "pid"}}},
      {"pc-nmol", {{"controller.type", "pc-nmol"}}},
      {"npc", {{"controller.type", "npc"}, {"controller.npc.max_time", "0"}}},
      // offset-free PC-NMOL as scenarios/dolphin_sea_state_3_offset_free.yaml sets it up
      {"pc-nmol-wave",
       {{"controller.type", "pc-nmol"},
        {"controller.horizon", "45"},
        {"controller.disturbance.model", "wave"},
        {"controller.disturbance.frequency", "1.1"},
        {"controller.disturbance.bias_noise", "0.02"},
        {"controller.disturbance.wave_noise", "0.3"},
        {"controller.disturbance.pitch_channel_scale", "0.125"},
        {"controller.disturbance.forecast_time", "1.5"}}},
  };
  return c;
}

std::vector<BenchmarkController> benchmark_controllers(const std::string& list) {
  const auto& known = builtin_benchmark_controllers();
  std::string names;
  for (const auto& k : known) names += (names.empty() ? "" : ", ") + k.name;
  if (list.empty()) return known;
  std::vector<BenchmarkController> out;
  std::set<std::string> seen;
  std::stringstream ss(list);
  for (std::string entry; std::getline(ss, entry, ',');) {
    BenchmarkController c;
    const auto eq = entry.find('=');
    c.name = entry.substr(0, eq);
    if (!valid_name(c.name)) {
      throw ScenarioError("--controllers: '" + c.name +
                          "': a controller name is lower-case letters, digits, '-' and '_' "
                          "(an entry is NAME or NAME=KEY=VALUE;KEY=VALUE...)");
    }
    if (eq == std::string::npos) {
      const auto it = std::find_if(known.begin(), known.end(),
                                   [&](const BenchmarkController& k) { return k.name == c.name; });
      if (it == known.end()) {
        throw ScenarioError("--controllers: unknown controller '" + c.name +
                            "'; expected one of: " + names +
                            ", or NAME=KEY=VALUE;KEY=VALUE... (scenario keys)");
      }
      c = *it;
    } else {
      std::stringstream os(entry.substr(eq + 1));
      for (std::string o; std::getline(os, o, ';');) {
        if (o.find('=') == std::string::npos) {
          throw ScenarioError("--controllers: " + c.name + ": '" + o +
                              "': expected KEY=VALUE (a scenario key)");
        }
        try {
          c.overrides.push_back(parse_override(o));
        } catch (const ScenarioError& e) {
          throw ScenarioError("--controllers: " + c.name + ": " + e.what());
        }
      }
      if (c.overrides.empty()) {
        throw ScenarioError("--controllers: " + c.name + ": no KEY=VALUE after '='");
      }
    }
    if (!seen.insert(c.name).second) {
      throw ScenarioError("--controllers: '" + c.name + "' is listed twice");
    }
    out.push_back(c);
  }
  if (out.empty()) throw ScenarioError("--controllers: no controller named");
  return out;
}

const std::vector<std::string>& benchmark_condition_keys() {
  static const std::vector<std::string> k = {"waves.significant_height",
                                             "waves.peak_period",
                                             "waves.encounter_angle_deg",
                                             "reference.depth",
                                             "initial.depth",
                                             "constraints.depth_min",
                                             "constraints.depth_max",
                                             "seed",
                                             "waves.seed"};
  return k;
}

Sweep benchmark_sweep(const BenchmarkSuite& suite, const BenchmarkController& c,
                      const BenchmarkSeaState& sea, const BenchmarkDepth& depth,
                      const std::string& base, const std::vector<std::string>& sets) {
  std::ostringstream y;
  y << "name: " << c.name << "_" << depth_dir(sea, depth) << "\n";
  y << "base: " << fs::path(base).filename().string() << "\n";
  y << "runs: " << suite.seeds << "\n";
  y << "seed: " << suite.seed << "\n";
  y << "parameters:\n";
  y << "  waves.encounter_angle_deg: {grid: [";
  for (size_t i = 0; i < suite.headings_deg.size(); ++i) {
    y << (i ? ", " : "") << number_text(suite.headings_deg[i]);
  }
  y << "]}\n";
  y << "  waves.significant_height: " << number_text(sea.significant_height) << "\n";
  y << "  waves.peak_period: " << number_text(sea.peak_period) << "\n";
  y << "  reference.depth: " << number_text(depth.depth) << "\n";
  y << "  initial.depth: " << number_text(depth.depth) << "\n";
  y << "  constraints.depth_min: " << number_text(depth.depth_min) << "\n";
  y << "  constraints.depth_max: " << number_text(depth.depth_max) << "\n";
  y << "pass:\n  require_status_ok: true\n  max_depth_violations: 0\n";

  // the suite's run length first, then the controller, then the user's keys
  std::vector<std::string> all = {"base.duration=" + number_text(suite.duration),
                                  "base.metrics.steady_start=" + number_text(suite.steady_start),
                                  "base.name=benchmark_" + c.name};
  for (const Override& o : c.overrides) all.push_back("base." + o.path + "=" + o.value);
  const size_t user = all.size();
  for (const std::string& s : sets) all.push_back("base." + s);
  const std::string source = (fs::path(base).parent_path() / ("benchmark " + c.name)).string();
  try {
    return parse_sweep(y.str(), source, all);
  } catch (const ScenarioError& e) {
    // name what the user wrote: the controller's entry or the --set
    std::string m = e.what();
    const std::string head = "--set base.";
    if (m.compare(0, head.size(), head) == 0) {
      const std::string rest = m.substr(head.size());
      bool from_controller = false;
      for (size_t i = 3; i < user; ++i) {
        const std::string key = all[i].substr(5, all[i].find('=') - 5);
        if (rest.compare(0, key.size(), key) == 0) from_controller = true;
      }
      m = (from_controller ? "--controllers " + c.name + ": " : std::string("--set ")) + rest;
    }
    throw ScenarioError(m);
  }
}

// ---- the LQG bound --------------------------------------------------------------------

namespace {

// The strips whose Morison inertia the bound's spectra sum: body x, diameter,
// length, the depth of their axis below the vehicle's reference point, and Cm.
struct InertiaStrips {
  std::vector<double> x, diameter, length;
  double axis_depth = 0;
  double cm = 0;
  double water_density = ocean::kWaterDensity;
};

InertiaStrips inertia_strips_of(const Scenario& s) {
  InertiaStrips out;
  if (s.plant.type == PlantType::kPaper) {
    const ocean::HullStrips strips = hull_strips_from(s);
    out.x = strips.x;
    out.diameter = strips.diameter;
    out.length = strips.dx;
    out.cm = s.waves.inertia_coefficient;
    return out;
  }
  // the hull the MuJoCo plant flies: its MJCF's strips, as perturbed
  physics::VehicleParams p;
  try {
    physics::ModelPtr m = physics::load_mjcf(s.model_path());
    p = physics::load_vehicle_params(m.get(), s.model_path());
    physics::apply_perturbation(s.perturb, m.get(), &p);
  } catch (const std::invalid_argument& e) {
    throw ScenarioError(s.source + ": plant.model: " + e.what());
  }
  out.x = p.strip_x;
  out.diameter = p.strip_diameter;
  out.length = p.strip_length;
  out.axis_depth = p.axis_z;
  out.cm = p.inertia_cm;
  out.water_density = p.water_density;
  return out;
}

}  // namespace

LoadSpectra wave_load_spectra(const Scenario& s, double depth) {
  LoadSpectra out;
  const ocean::SeaSpec& sea = s.waves.sea;
  if (sea.spectrum == ocean::SpectrumType::kNone) return out;
  const ocean::TargetSpectrum spectrum(sea);
  const InertiaStrips strips = inertia_strips_of(s);
  const double cm = strips.cm, z = depth + strips.axis_depth;
  const double U = s.vehicle.speed, ch = std::cos(sea.heading);
  const int n = 4000;
  const double dw = (sea.omega_max - sea.omega_min) / n;
  const double top = sea.omega_max + sea.omega_max * sea.omega_max / ocean::kGravity * U;
  const size_t bins = static_cast<size_t>(std::ceil(top / out.d_omega)) + 2;
  out.heave.assign(bins, 0.0);
  out.pitch.assign(bins, 0.0);
  for (size_t b = 0; b < bins; ++b) out.omega.push_back(b * out.d_omega);
  for (int i = 0; i < n; ++i) {
    const double w = sea.omega_min + (i + 0.5) * dw;
    const double k = w * w / ocean::kGravity;
    const double acc = w * w * std::exp(-k * z);  // per metre of amplitude
    std::complex<double> hz = 0, hm = 0;
    for (size_t j = 0; j < strips.x.size(); ++j) {
      const double a = M_PI * strips.diameter[j] * strips.diameter[j] / 4.0;
      const std::complex<double> f = strips.water_density * cm * a * strips.length[j] * acc *
                                     std::polar(1.0, -k * ch * strips.x[j]);
      hz += f;
      hm -= strips.x[j] * f;
    }
    const double var = spectrum.density(w) * dw;  // elevation variance of the bin
    const double we = std::abs(w - k * U * ch);
    const size_t b = std::min(bins - 1, static_cast<size_t>(std::lround(we / out.d_omega)));
    out.heave[b] += var * std::norm(hz) / out.d_omega;
    out.pitch[b] += var * std::norm(hm) / out.d_omega;
  }
  return out;
}

DepthBound lqg_depth_bound(const Scenario& s) {
  DepthBound r;
  const double depth = s.reference.depth_at(s.duration);
  const LoadSpectra spectra = wave_load_spectra(s, depth);
  const DiveModel m = paper_model();
  const double Ts = s.controller.period();
  const Matrix4 A = Matrix4::Identity() + (m.A - Matrix4::Identity()) * (Ts / m.Ts);
  const Matrix42 B = m.B * (Ts / m.Ts);
  const bool calm = spectra.omega.empty();
  double vz = 0, vm = 0;
  for (size_t i = 0; i < spectra.heave.size(); ++i) {
    vz += spectra.heave[i] * spectra.d_omega;
    vm += spectra.pitch[i] * spectra.d_omega;
  }
  r.heave_force_std = std::sqrt(vz);
  r.pitch_moment_std = std::sqrt(vm);

  const int n = calm ? 4 : 8;
  LqgProblem p;
  p.A = Eigen::MatrixXd::Zero(n, n);
  p.A.topLeftCorner(4, 4) = A;
  p.B = Eigen::MatrixXd::Zero(n, 2);
  p.B.topRows(4) = B;
  p.C = Eigen::MatrixXd::Zero(2, n);
  p.C(0, kDepth) = 1;
  p.C(1, kPitch) = 1;
  const double sz = std::max(1e-6, s.sensors.depth_noise_std);
  const double st = std::max(1e-6, s.sensors.pitch_noise_std);
  p.V = Eigen::Vector2d(sz * sz, st * st).asDiagonal();
  p.Cz = Eigen::RowVectorXd::Zero(n);
  p.Cz(kDepth) = 1;
  if (calm) {
    // no disturbance: a tiny one keeps the filter equation regular
    p.G = Eigen::MatrixXd::Identity(4, 4);
    p.W = 1e-10 * Eigen::MatrixXd::Identity(4, 4);
  } else {
    r.heave = fit_shaping_filter(spectra.omega, spectra.heave);
    r.pitch = fit_shaping_filter(spectra.omega, spectra.pitch);
    const SampledFilter fz = sample_filter(r.heave, Ts);
    const SampledFilter fm = sample_filter(r.pitch, Ts);
    const double scale = s.waves.load_scale;
    p.A.block(4, 4, 2, 2) = fz.Phi;
    p.A.block(6, 6, 2, 2) = fm.Phi;
    // the physical mapping of the paper plant: acceleration = load / mass, times Ts
    p.A.block(kHeaveVel, 4, 1, 2) = fz.C * (Ts * scale / s.vehicle.heave_mass);
    p.A.block(kPitchRate, 6, 1, 2) = fm.C * (Ts * scale / s.vehicle.pitch_inertia);
    p.G = Eigen::MatrixXd::Zero(n, 4);
    p.G.bottomRows(4) = Eigen::MatrixXd::Identity(4, 4);
    p.W = Eigen::MatrixXd::Zero(4, 4);
    p.W.topLeftCorner(2, 2) = fz.Qd;
    p.W.bottomRightCorner(2, 2) = fm.Qd;
  }
  double last = NAN;
  for (double rho = 1e-2; rho >= 1e-12; rho /= 10) {
    p.rho = rho;
    LqgSolution sol;
    try {
      sol = solve_lqg(p);
    } catch (const std::exception&) {
      if (std::isnan(last)) throw;
      break;  // ill-conditioned this cheap: keep the last solution
    }
    const double v = sol.output_variance;
    r.rho = rho;
    r.depth_rmse = std::sqrt(v);
    r.input_rms = std::sqrt(sol.input_variance);
    if (std::isfinite(last) && std::abs(last - v) <= 1e-3 * last) break;
    last = v;
  }
  // the deflection-limited bound: bisection on log10(rho) for E u'u = cap
  const double cap = s.constraints.actuator.bow_limit * s.constraints.actuator.bow_limit +
                     s.constraints.actuator.stern_limit * s.constraints.actuator.stern_limit;
  r.depth_rmse_deflection = r.depth_rmse;
  r.rho_deflection = r.rho;
  if (r.input_rms * r.input_rms > cap) {
    double lo = std::log10(r.rho), hi = 8.0;
    for (int i = 0; i < 60 && hi - lo > 1e-6; ++i) {
      const double mid = 0.5 * (lo + hi);
      p.rho = std::pow(10.0, mid);
      const LqgSolution sol = solve_lqg(p);
      if (sol.input_variance > cap) {
        lo = mid;
      } else {
        hi = mid;
        r.rho_deflection = p.rho;
        r.depth_rmse_deflection = std::sqrt(sol.output_variance);
      }
    }
  }
  // the rate- and deflection-limited bound: per-elevator variance caps
  const ActuatorLimits& lim = s.constraints.actuator;
  VarianceCaps caps;
  caps.input_cap =
      Eigen::Vector2d(lim.bow_limit * lim.bow_limit, lim.stern_limit * lim.stern_limit);
  caps.step_cap = Eigen::VectorXd::Constant(2, (lim.rate_limit * Ts) * (lim.rate_limit * Ts));
  r.rate_bound = solve_rate_limited_lqg(p, caps);
  r.depth_rmse_rate = std::sqrt(std::max(0.0, r.rate_bound.bound_variance));
  return r;
}

// ---- the leaderboard -------------------------------------------------------------------

ordered_json benchmark_leaderboard(
    const BenchmarkSuite& suite, const std::vector<BenchmarkController>& controllers,
    const std::vector<std::vector<std::vector<Sweep>>>& sweeps,
    const std::vector<std::vector<std::vector<SweepRecords>>>& records,
    const ordered_json& timing) {
  ordered_json b;
  b["version"] = suite.version;
  ordered_json su;
  su["plant"] = "mujoco";
  ordered_json seas = ordered_json::array();
  for (const auto& s : suite.sea_states) {
    seas.push_back({{"name", s.name},
                    {"number", s.number},
                    {"significant_height", s.significant_height},
                    {"peak_period", s.peak_period},
                    {"spectrum", "pierson-moskowitz"}});
  }
  su["sea_states"] = seas;
  su["headings_deg"] = suite.headings_deg;
  ordered_json depths = ordered_json::array();
  for (const auto& d : suite.depths) {
    depths.push_back({{"depth", d.depth}, {"depth_min", d.depth_min}, {"depth_max", d.depth_max}});
  }
  su["depths"] = depths;
  su["seeds"] = suite.seeds;
  su["duration"] = suite.duration;
  su["steady_start"] = suite.steady_start;
  su["sweep_seed"] = suite.seed;
  su["depth_rmse"] =
      "mean over the runs of depth_rmse_settled (after steady_start); ci95: Student t "
      "interval over the seeds of each seed's mean over the conditions (headings x depths)";
  b["suite"] = su;
  ordered_json cs = ordered_json::array();
  for (const auto& c : controllers) {
    ordered_json o = ordered_json::object();
    for (const Override& v : c.overrides) o[v.path] = v.value;
    cs.push_back({{"name", c.name}, {"overrides", o}});
  }
  b["controllers"] = cs;

  // the bound of each condition (its scenario: draw 0 of the first controller's sweep)
  ordered_json bound;
  bound["method"] =
      "LQG (H2-optimal) controller of the paper's linear model (A, B at the control "
      "period, no g, no input or rate limits) with the wave heave force and pitch moment as "
      "independent second-order shaping filters K s/(s^2 + 2 zeta w0 s + w0^2) fitted to "
      "their encounter spectra at the depth (Morison inertia load on the hull the plant "
      "flies: the MJCF's strips for MuJoCo, the scenario's cylinder for the paper plant), "
      "the physical load mapping, and the scenario's sensor noise; current "
      "estimator; input weight rho lowered until the depth variance converged. "
      "depth_rmse_deflection: rho raised until E u'u = bow_limit^2 + stern_limit^2. "
      "depth_rmse_rate: the input as a state (u(k) = u(k-1) + du(k)), per elevator E u_i^2 "
      "<= limit_i^2 and E du_i^2 <= (rate_limit Ts)^2 by Lagrange multipliers (the LQG of "
      "the multiplier-weighted cost), the dual maximized by coordinate ascent; the square "
      "root of the dual value";
  ordered_json bound_ss = ordered_json::object();
  std::vector<double> bound_mean(suite.sea_states.size(), 0.0);
  for (size_t si = 0; si < suite.sea_states.size(); ++si) {
    ordered_json conds = ordered_json::array();
    double sum = 0, sum_deflection = 0, sum_rate = 0;
    long count = 0;
    for (size_t di = 0; di < suite.depths.size(); ++di) {
      const Sweep& sw = sweeps[0][si][di];
      for (long point = 0; point < sw.grid_points(); ++point) {
        const SweepRun run = make_sweep_run(sw, point);
        const DepthBound db = lqg_depth_bound(run.scenario);
        sum += db.depth_rmse;
        sum_deflection += db.depth_rmse_deflection;
        sum_rate += db.depth_rmse_rate;
        ++count;
        conds.push_back(
            {{"heading_deg", suite.headings_deg[point]},
             {"depth", suite.depths[di].depth},
             {"depth_rmse", db.depth_rmse},
             {"input_rms", db.input_rms},
             {"rho", db.rho},
             {"depth_rmse_deflection", db.depth_rmse_deflection},
             {"rho_deflection", db.rho_deflection},
             {"depth_rmse_rate", db.depth_rmse_rate},
             {"rate_bound",
              {{"deflection_multipliers", {db.rate_bound.mu(kBow), db.rate_bound.mu(kStern)}},
               {"rate_multipliers", {db.rate_bound.lambda(kBow), db.rate_bound.lambda(kStern)}},
               {"deflection_rms",
                {std::sqrt(db.rate_bound.lqg.input_variance(kBow)),
                 std::sqrt(db.rate_bound.lqg.input_variance(kStern))}},
               {"step_rms",
                {std::sqrt(db.rate_bound.lqg.step_variance(kBow)),
                 std::sqrt(db.rate_bound.lqg.step_variance(kStern))}},
               {"depth_rmse_primal", std::sqrt(db.rate_bound.lqg.output_variance)},
               {"kkt_residual", db.rate_bound.kkt_residual},
               {"converged", db.rate_bound.converged}}},
             {"heave_force_std", db.heave_force_std},
             {"pitch_moment_std", db.pitch_moment_std},
             {"heave_filter",
              {{"omega0", db.heave.omega0}, {"zeta", db.heave.zeta}, {"gain", db.heave.gain}}},
             {"pitch_filter",
              {{"omega0", db.pitch.omega0}, {"zeta", db.pitch.zeta}, {"gain", db.pitch.gain}}}});
      }
    }
    bound_mean[si] = count ? sum / count : NAN;
    bound_ss[suite.sea_states[si].name] = {
        {"depth_rmse", number(bound_mean[si])},
        {"depth_rmse_deflection", number(count ? sum_deflection / count : NAN)},
        {"depth_rmse_rate", number(count ? sum_rate / count : NAN)},
        {"conditions", conds}};
  }
  bound["by_sea_state"] = bound_ss;
  b["bound"] = bound;

  ordered_json results = ordered_json::object();
  for (size_t ci = 0; ci < controllers.size(); ++ci) {
    ordered_json per = ordered_json::object();
    for (size_t si = 0; si < suite.sea_states.size(); ++si) {
      long runs = 0, failed = 0, pitch_runs = 0, pitch_samples = 0, depth_runs = 0, timed = 0;
      double max_pitch = 0, travel = 0, rate_use = 0, time = 0;
      std::vector<double> seed_sum(suite.seeds, 0.0), seed_n(suite.seeds, 0.0);
      double rate_limit = 0;
      for (size_t di = 0; di < suite.depths.size(); ++di) {
        rate_limit = sweeps[ci][si][di].base.constraints.actuator.rate_limit;
        for (const auto& [index, rec] : records[ci][si][di]) {
          ++runs;
          const long draw = rec.value("draw", 0L);
          if (rec.value("status", "") != "ok") ++failed;
          const double rmse = metric_of(rec, "depth_rmse_settled");
          if (rec.value("status", "") == "ok" && std::isfinite(rmse) && draw < suite.seeds) {
            seed_sum[draw] += rmse;
            seed_n[draw] += 1;
          }
          max_pitch = std::max(max_pitch, metric_of(rec, "max_abs_pitch"));
          const double pv = metric_of(rec, "violations.pitch");
          pitch_samples += std::isfinite(pv) ? static_cast<long>(pv) : 0;
          pitch_runs += pv > 0 ? 1 : 0;
          depth_runs += metric_of(rec, "violations.depth") > 0 ? 1 : 0;
          const double t = metric_of(rec, "simulated_time");
          if (std::isfinite(t) && t > 0) {
            travel += 0.5 * (metric_of(rec, "bow_travel") + metric_of(rec, "stern_travel"));
            time += t;
            rate_use += 0.5 * (metric_of(rec, "bow_rate_rms") + metric_of(rec, "stern_rate_rms"));
            ++timed;
          }
        }
      }
      std::vector<double> means;
      for (long d = 0; d < suite.seeds; ++d) {
        if (seed_n[d] > 0) means.push_back(seed_sum[d] / seed_n[d]);
      }
      double mean = NAN, half = NAN;
      if (!means.empty()) {
        mean = 0;
        for (double v : means) mean += v;
        mean /= means.size();
      }
      if (means.size() >= 2) {
        double var = 0;
        for (double v : means) var += (v - mean) * (v - mean);
        var /= means.size() - 1;
        half = t975(static_cast<long>(means.size()) - 1) * std::sqrt(var / means.size());
      }
      ordered_json r;
      r["runs"] = runs;
      r["failed_runs"] = failed;
      r["depth_rmse"] = {{"mean", number(mean)},
                         {"ci95_low", number(mean - half)},
                         {"ci95_high", number(mean + half)},
                         {"seeds", means.size()}};
      r["ratio_to_bound"] = number(mean / bound_mean[si]);
      r["ratio_to_deflection_bound"] =
          number(mean / bound_ss[suite.sea_states[si].name]["depth_rmse_deflection"].get<double>());
      r["ratio_to_rate_bound"] =
          number(mean / bound_ss[suite.sea_states[si].name]["depth_rmse_rate"].get<double>());
      r["max_abs_pitch_deg"] = number(max_pitch * kRadToDeg);
      r["pitch_violation_runs"] = pitch_runs;
      r["pitch_violation_samples"] = pitch_samples;
      r["depth_bound_runs"] = depth_runs;
      r["elevator_travel_deg_per_s"] = number(time > 0 ? travel / time * kRadToDeg : NAN);
      r["elevator_rate_use"] =
          number(timed > 0 && rate_limit > 0 ? rate_use / timed / rate_limit : NAN);
      per[suite.sea_states[si].name] = r;
    }
    results[controllers[ci].name] = per;
  }
  b["results"] = results;
  b["timing"] = timing;
  return b;
}

std::string leaderboard_markdown(const ordered_json& b) {
  auto f = [](const ordered_json& v, const char* fmt) {
    if (!v.is_number()) return std::string("-");
    char buf[64];
    std::snprintf(buf, sizeof buf, fmt, v.get<double>());
    return std::string(buf);
  };
  std::ostringstream o;
  const auto& su = b["suite"];
  o << "# Depth-keeping leaderboard (" << b["version"].get<std::string>() << ")\n\n";
  o << "MuJoCo DOLPHIN Mk II; Pierson-Moskowitz seas";
  for (const auto& s : su["sea_states"]) {
    o << ", " << s["name"].get<std::string>() << " (Hs " << f(s["significant_height"], "%g")
      << " m, Tp " << f(s["peak_period"], "%g") << " s)";
  }
  o << "; headings";
  for (const auto& h : su["headings_deg"]) o << " " << f(h, "%g");
  o << " deg (0 = following sea); depths";
  for (const auto& d : su["depths"]) {
    o << " " << f(d["depth"], "%g") << " m (bounds " << f(d["depth_min"], "%g") << "-"
      << f(d["depth_max"], "%g") << " m)";
  }
  o << "; " << su["seeds"].get<long>() << " seeds; " << f(su["duration"], "%g")
    << " s runs from the reference depth, statistics after " << f(su["steady_start"], "%g")
    << " s.\n\n";
  o << "Depth RMSE: the mean over the runs; 95 % CI: Student t over the seeds' means of "
       "the conditions. LQG bound: the mean over the same conditions of the depth RMSE of "
       "the H2-optimal controller of the paper's linear model in the same wave load and "
       "sensor noise, without input limits; deflection-limited: the same with the input's "
       "mean square held to bow_limit^2 + stern_limit^2 (a bound for every controller "
       "within the deflection limits); rate-limited: with each elevator's mean square "
       "held to its limit^2 and its mean square step to (rate_limit Ts)^2 too (a bound "
       "for every controller within the deflection and rate limits); ratio: the "
       "controller's mean over the bound. Pitch "
       "violations: runs (samples) past the pitch bound. Depth-bound "
       "runs: runs that left [depth_min, depth_max] (a broach at 0 m). Elevator travel: "
       "per elevator, per second; rate use: RMS rate over the rate limit.\n\n";
  o << "| controller | sea state | runs | failed | depth RMSE [m] | 95 % CI [m] | LQG bound [m] "
       "| ratio | deflection-limited bound [m] | ratio | rate-limited bound [m] | ratio | max abs "
       "pitch [deg] | pitch violations | depth-bound runs | elevator travel [deg/s] | rate use "
       "|\n";
  o << "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& [name, per] : b["results"].items()) {
    for (const auto& [ss, r] : per.items()) {
      const auto& d = r["depth_rmse"];
      o << "| " << name << " | " << ss << " | " << r["runs"].get<long>() << " | "
        << r["failed_runs"].get<long>() << " | " << f(d["mean"], "%.3f") << " | "
        << f(d["ci95_low"], "%.3f") << " - " << f(d["ci95_high"], "%.3f") << " | "
        << f(b["bound"]["by_sea_state"][ss]["depth_rmse"], "%.4f") << " | "
        << f(r["ratio_to_bound"], "%.1f") << " | "
        << f(b["bound"]["by_sea_state"][ss]["depth_rmse_deflection"], "%.4f") << " | "
        << f(r["ratio_to_deflection_bound"], "%.1f") << " | "
        << f(b["bound"]["by_sea_state"][ss]["depth_rmse_rate"], "%.4f") << " | "
        << f(r["ratio_to_rate_bound"], "%.2f") << " | " << f(r["max_abs_pitch_deg"], "%.2f")
        << " | " << r["pitch_violation_runs"].get<long>() << " ("
        << r["pitch_violation_samples"].get<long>() << ") | " << r["depth_bound_runs"].get<long>()
        << " | " << f(r["elevator_travel_deg_per_s"], "%.2f") << " | "
        << (r["elevator_rate_use"].is_number()
                ? f(ordered_json(100.0 * r["elevator_rate_use"].get<double>()), "%.0f %%")
                : std::string("-"))
        << " |\n";
    }
  }
  o << "\n## Timing\n\n";
  o << "Machine-dependent, not part of the reproducible leaderboard: one run per controller "
       "and sea state (the first depth, heading "
    << f(b["timing"].value("heading_deg", ordered_json()), "%g")
    << " deg, seed draw 0) timed alone after the suite.\n\n";
  o << "| controller | sea state | median solve time [us] | run wall time [s] |\n";
  o << "|---|---|---|---|\n";
  if (b["timing"].contains("runs")) {
    for (const auto& [name, per] : b["timing"]["runs"].items()) {
      for (const auto& [ss, t] : per.items()) {
        o << "| " << name << " | " << ss << " | " << f(t["solve_time_us_median"], "%.1f") << " | "
          << f(t["wall_time_s"], "%.2f") << " |\n";
      }
    }
  }
  return o.str();
}

// ---- figures --------------------------------------------------------------------------

namespace {

bool write_benchmark_figures(const BenchmarkSuite& suite, const ordered_json& b,
                             const std::vector<BenchmarkController>& controllers,
                             const std::vector<std::vector<std::vector<SweepRecords>>>& records,
                             const std::string& dir, std::string* error) {
  report::Figure rmse;
  rmse.title = "Depth RMSE";
  rmse.xlabel = "sea state";
  for (const auto& s : suite.sea_states) {
    rmse.xlabel += " " + std::to_string(s.number) + ": Hs " + number_text(s.significant_height) +
                   " m" + (&s == &suite.sea_states.back() ? "" : ",");
  }
  rmse.height = 600;
  report::Panel p;
  p.title = "by sea state: mean over headings, depths and seeds; bars: 95 % CI over the seeds";
  p.ylabel = "depth RMSE [m]";
  p.log_y = true;
  const double nc = static_cast<double>(controllers.size());
  for (size_t ci = 0; ci < controllers.size(); ++ci) {
    report::Series line;
    line.label = controllers[ci].name;
    line.color = static_cast<int>(ci);
    const double offset = (static_cast<double>(ci) - 0.5 * (nc - 1)) * 0.04;
    for (const auto& s : suite.sea_states) {
      const auto& d = b["results"][controllers[ci].name][s.name]["depth_rmse"];
      if (!d["mean"].is_number()) continue;
      line.x.push_back(s.number + offset);
      line.y.push_back(d["mean"].get<double>());
      if (d["ci95_low"].is_number()) {
        report::Series bar;
        bar.color = line.color;
        bar.x = {s.number + offset, s.number + offset};
        bar.y = {std::max(1e-3, d["ci95_low"].get<double>()), d["ci95_high"].get<double>()};
        p.series.push_back(bar);
      }
    }
    p.series.push_back(line);
  }
  const char* bound_keys[] = {"depth_rmse", "depth_rmse_deflection", "depth_rmse_rate"};
  const char* bound_labels[] = {"LQG bound", "LQG bound, deflection-limited",
                                "LQG bound, rate- and deflection-limited"};
  for (int k = 0; k < 3; ++k) {
    report::Series lqg;
    lqg.label = bound_labels[k];
    lqg.dashed = true;
    lqg.color = static_cast<int>(controllers.size()) + k;
    for (const auto& s : suite.sea_states) {
      const auto& v = b["bound"]["by_sea_state"][s.name][bound_keys[k]];
      if (!v.is_number()) continue;
      lqg.x.push_back(s.number);
      lqg.y.push_back(v.get<double>());
    }
    p.series.push_back(lqg);
  }
  // room on both sides for the bars (draws nothing)
  report::Series room;
  room.x = {suite.sea_states.front().number - 0.3, suite.sea_states.back().number + 0.3};
  room.y = {NAN, NAN};
  p.series.push_back(room);
  rmse.panels.push_back(p);

  report::Figure dist;
  dist.title = "Depth RMSE of every run (" + suite.version + ")";
  dist.xlabel = "heading [deg] (0 = following sea); controllers side by side";
  dist.columns = 1;
  for (size_t si = 0; si < suite.sea_states.size(); ++si) {
    report::Panel q;
    q.title = suite.sea_states[si].name + " (Hs " +
              number_text(suite.sea_states[si].significant_height) + " m)";
    q.ylabel = "depth RMSE [m]";
    for (size_t ci = 0; ci < controllers.size(); ++ci) {
      report::Series pts;
      pts.label = controllers[ci].name;
      pts.color = static_cast<int>(ci);
      pts.points = true;
      const double offset =
          (static_cast<double>(ci) - 0.5 * (controllers.size() - 1)) * 6.0;  // deg apart
      for (size_t di = 0; di < suite.depths.size(); ++di) {
        for (const auto& [index, rec] : records[ci][si][di]) {
          const double v = metric_of(rec, "depth_rmse_settled");
          const long point = rec.value("point", 0L);
          if (!std::isfinite(v) || point >= static_cast<long>(suite.headings_deg.size())) continue;
          pts.x.push_back(suite.headings_deg[point] + offset);
          pts.y.push_back(v);
        }
      }
      q.series.push_back(pts);
    }
    dist.panels.push_back(q);
  }
  const fs::path figs = fs::path(dir) / "figures";
  create_output_directory(figs.string());
  std::string e1, e2;
  const bool ok1 = report::write_png(rmse, (figs / "depth_rmse_by_sea_state.png").string(), &e1);
  const bool ok2 = report::write_png(dist, (figs / "depth_rmse_runs.png").string(), &e2);
  if (!ok1 || !ok2) *error = !ok1 ? e1 : e2;
  return ok1 && ok2;
}

}  // namespace

// ---- running ------------------------------------------------------------------------------

BenchmarkOutcome run_benchmark(const BenchmarkOptions& opt) {
  const auto start = std::chrono::steady_clock::now();
  if (opt.out_dir.empty()) throw ScenarioError("--out: a results directory is required");
  const BenchmarkSuite suite = benchmark_suite(opt.quick);
  const auto& fixed = benchmark_condition_keys();
  for (const std::string& s : opt.sets) {
    const Override o = parse_override(s);
    if (std::find(fixed.begin(), fixed.end(), o.path) != fixed.end()) {
      throw ScenarioError("--set " + o.path +
                          ": the benchmark's suite sets this key for each condition");
    }
  }
  for (const BenchmarkController& c : opt.controllers) {
    for (const Override& o : c.overrides) {
      if (std::find(fixed.begin(), fixed.end(), o.path) != fixed.end()) {
        throw ScenarioError("--controllers " + c.name + ": " + o.path +
                            ": the benchmark's suite sets this key for each condition");
      }
    }
  }

  // every sweep parsed and every controller built once before any run
  const size_t nc = opt.controllers.size(), ns = suite.sea_states.size(), nd = suite.depths.size();
  std::vector<std::vector<std::vector<Sweep>>> sweeps(
      nc, std::vector<std::vector<Sweep>>(ns, std::vector<Sweep>(nd)));
  for (size_t ci = 0; ci < nc; ++ci) {
    for (size_t si = 0; si < ns; ++si) {
      for (size_t di = 0; di < nd; ++di) {
        sweeps[ci][si][di] = benchmark_sweep(suite, opt.controllers[ci], suite.sea_states[si],
                                             suite.depths[di], opt.base, opt.sets);
      }
    }
    const SweepRun run = make_sweep_run(sweeps[ci][0][0], 0);
    try {
      const RunModel model = build_run_model(run.scenario);
      ClosedLoop parts(model);
    } catch (const std::exception& e) {
      throw ScenarioError("--controllers " + opt.controllers[ci].name +
                          ": the controller cannot be built: " + e.what());
    }
  }

  BenchmarkOutcome out;
  std::vector<std::vector<std::vector<SweepRecords>>> records(
      nc, std::vector<std::vector<SweepRecords>>(ns, std::vector<SweepRecords>(nd)));
  bool complete = true;
  for (size_t ci = 0; ci < nc && !out.interrupted; ++ci) {
    for (size_t si = 0; si < ns && !out.interrupted; ++si) {
      for (size_t di = 0; di < nd && !out.interrupted; ++di) {
        SweepOptions so;
        so.jobs = opt.jobs;
        so.shard_index = opt.shard_index;
        so.shard_count = opt.shard_count;
        so.quiet = opt.quiet;
        so.out_dir = (fs::path(opt.out_dir) / "runs" / opt.controllers[ci].name /
                      depth_dir(suite.sea_states[si], suite.depths[di]))
                         .string();
        const SweepOutcome r = run_sweep(sweeps[ci][si][di], so);
        out.executed += r.executed;
        out.resumed += r.resumed;
        out.errors += r.errors;
        out.interrupted = r.interrupted;
        records[ci][si][di] = r.records;
        complete =
            complete && static_cast<long>(r.records.size()) == sweeps[ci][si][di].total_runs();
      }
    }
  }
  out.complete = complete && !out.interrupted && out.errors == 0;
  if (!out.complete) {
    out.wall_time_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return out;
  }

  // timing: one run per controller and sea state, alone, after the suite
  ordered_json timing;
  const size_t point = suite.headings_deg.size() > 1 ? 1 : 0;
  timing["heading_deg"] = suite.headings_deg[point];
  timing["depth"] = suite.depths[0].depth;
  ordered_json truns = ordered_json::object();
  for (size_t ci = 0; ci < nc && !interrupt_requested(); ++ci) {
    ordered_json per = ordered_json::object();
    for (size_t si = 0; si < ns && !interrupt_requested(); ++si) {
      const SweepRun run = make_sweep_run(sweeps[ci][si][0], static_cast<long>(point));
      RunOptions ro;
      ro.quiet = true;
      ro.figures = false;
      const auto t0 = std::chrono::steady_clock::now();
      const RunOutcome ro_out = execute_run(run.scenario, ro);
      const double wall =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      per[suite.sea_states[si].name] = {
          {"solve_time_us_median", number(ro_out.metrics.solve_time_us_median)},
          {"wall_time_s", wall}};
    }
    truns[opt.controllers[ci].name] = per;
  }
  timing["runs"] = truns;

  out.leaderboard = benchmark_leaderboard(suite, opt.controllers, sweeps, records, timing);
  OutputFailures failures;
  failures.attempt([&] {
    write_output_file((fs::path(opt.out_dir) / "leaderboard.json").string(),
                      out.leaderboard.dump(2) + "\n");
  });
  failures.attempt([&] {
    write_output_file((fs::path(opt.out_dir) / "leaderboard.md").string(),
                      leaderboard_markdown(out.leaderboard));
  });
  failures.attempt([&] {
    write_benchmark_figures(suite, out.leaderboard, opt.controllers, records, opt.out_dir,
                            &out.figure_error);
  });
  out.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  failures.throw_if_any();
  return out;
}

}  // namespace auvdive
