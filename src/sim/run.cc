#include "src/sim/run.h"

#include <cmath>
#include <cstdio>
#include <filesystem>

#include "controllers/dive_model/units.h"
#include "src/physics/mujoco_plant.h"
#include "src/report/output_file.h"
#include "src/report/plot.h"
#include "src/sim/ocean_setup.h"
#include "src/sim/progress.h"
#include "src/sim/run_directory.h"
#include "src/sim/trajectory.h"

namespace auvdive {

namespace fs = std::filesystem;

std::string log_csv_header(std::span<const char* const> plant_columns) {
  std::string h =
      "t,depth,pitch,heave_vel,pitch_rate,depth_est,pitch_est,heave_vel_est,pitch_rate_est,"
      "depth_meas,pitch_meas,bow_cmd,stern_cmd,bow,stern,depth_ref,pitch_ref,"
      "wave_heave_force,wave_pitch_moment,qp_iterations,qp_status,max_violation,"
      "cmp_heave_vel_est,cmp_pitch_rate_est";
  for (const char* c : plant_columns) h += std::string(",") + c;
  return h + "\n";
}

std::string log_csv_row(const LogRow& r) {
  char buf[1024];
  std::snprintf(buf, sizeof buf,
                "%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,"
                "%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%d,%s,%.6g,%.10g,%.10g\n",
                r.t, r.x[kDepth], r.x[kPitch], r.x[kHeaveVel], r.x[kPitchRate], r.x_hat[kDepth],
                r.x_hat[kPitch], r.x_hat[kHeaveVel], r.x_hat[kPitchRate], r.y[0], r.y[1],
                r.u_cmd[kBow], r.u_cmd[kStern], r.fins[kBow], r.fins[kStern], r.ref[0], r.ref[1],
                r.wave[0], r.wave[1], r.iterations, solve_status_name(r.status), r.max_violation,
                r.x_cmp[kHeaveVel], r.x_cmp[kPitchRate]);
  std::string line(buf);
  if (r.n_plant > 0) {
    line.pop_back();  // the newline
    for (int i = 0; i < r.n_plant; ++i) {
      std::snprintf(buf, sizeof buf, ",%.10g", r.plant[i]);
      line += buf;
    }
    line += '\n';
  }
  return line;
}

namespace {

using nlohmann::json;

// NaN has no JSON form: write null
json number(double v) {
  return std::isfinite(v) ? json(v) : json(nullptr);
}

// j[key] for a dotted key ("violations.fins" nests).
json& at_path(json& j, const std::string& key) {
  const auto dot = key.find('.');
  return dot == std::string::npos ? j[key] : at_path(j[key.substr(0, dot)], key.substr(dot + 1));
}

std::string observer_name(ObserverType t) {
  return choice_name("observer.type", t);
}

}  // namespace

double wall_clock_limit(const Scenario& s) {
  return s.controller.type == ControllerType::kNpc ? s.controller.npc.max_time : 0.0;
}

nlohmann::json make_summary(const Scenario& s, const LoopResult& loop, const Metrics& m) {
  json j;
  j["status"] = loop.status;
  j["scenario"] = s.name;
  j["plant"] = choice_name("plant.type", s.plant.type);
  j["controller"] = choice_name("controller.type", s.controller.type);
  j["observer"] = observer_name(s.observer.type);
  j["seed"] = s.seed;
  j["duration"] = s.duration;
  for (const MetricInfo& info : metric_table()) {
    if (!metric_present(info, m)) continue;  // a plant column the run does not have
    at_path(j, info.key) = info.real ? number(m.*info.real) : json(m.*info.count);
  }
  if (s.observer.compare) {
    j["observers"] = {{observer_name(s.observer.type),
                       {{"rmse_heave_vel", number(m.observer_rmse_heave_vel)},
                        {"rmse_pitch_rate", number(m.observer_rmse_pitch_rate)}}},
                      {observer_name(compared_observer(s.observer.type)),
                       {{"rmse_heave_vel", number(m.compare_rmse_heave_vel)},
                        {"rmse_pitch_rate", number(m.compare_rmse_pitch_rate)}}}};
  }
  j["qp_status_counts"] = m.status_counts;
  j["reproducible"] = wall_clock_limit(s) == 0.0;
  return j;
}

namespace {

std::vector<double> column(const std::vector<LogRow>& rows, double (*get)(const LogRow&)) {
  std::vector<double> v;
  v.reserve(rows.size());
  for (const LogRow& r : rows) v.push_back(get(r));
  return v;
}

}  // namespace

bool write_run_figures(const Scenario& s, const std::vector<LogRow>& rows, const std::string& dir,
                       std::string* error) {
  using report::Figure;
  using report::Panel;
  using report::Series;
  if (rows.empty()) return true;
  const auto t = column(rows, [](const LogRow& r) { return r.t; });
  const std::string observer = observer_name(s.observer.type);
  const std::string other = observer_name(compared_observer(s.observer.type));
  const std::string title = s.name + " (" + choice_name("controller.type", s.controller.type) +
                            ", " + observer + ", " + choice_name("plant.type", s.plant.type) +
                            " plant)";
  const OutputLimits& bounds = s.constraints.outputs;
  const double lim_deg = bounds.pitch_limit * kRadToDeg;

  // depth and pitch against their references
  Figure f1;
  f1.title = title;
  f1.panels.push_back(Panel{
      "depth (down +)",
      "depth [m]",
      {Series{"depth", t, column(rows, [](const LogRow& r) { return r.x[kDepth]; })},
       Series{"reference", t, column(rows, [](const LogRow& r) { return r.ref[0]; }), -1, true}},
      {bounds.depth_min, bounds.depth_max}});
  f1.panels.push_back(Panel{
      "pitch (nose-up +)",
      "pitch [deg]",
      {Series{"pitch", t, column(rows, [](const LogRow& r) { return r.x[kPitch] * kRadToDeg; })},
       Series{"reference", t, column(rows, [](const LogRow& r) { return r.ref[1] * kRadToDeg; }),
              -1, true}},
      {-lim_deg, lim_deg}});
  if (!report::write_png(f1, dir + "/figures/depth_pitch.png", error)) return false;

  // elevators: angles and rates
  const ActuatorLimits& act = s.constraints.actuator;
  const double rl = act.rate_limit * kRadToDeg;
  Figure f2;
  f2.title = title;
  std::vector<double> rates[2];
  for (const int e : {kBow, kStern}) {
    const char* name = e == kBow ? "bow" : "stern";
    const double lim = (e == kBow ? act.bow_limit : act.stern_limit) * kRadToDeg;
    std::vector<double> angle, command;
    rates[e].assign(rows.size(), 0.0);
    for (size_t k = 0; k < rows.size(); ++k) {
      angle.push_back(rows[k].fins[e] * kRadToDeg);
      command.push_back(rows[k].u_cmd[e] * kRadToDeg);
      if (k > 0) {
        rates[e][k] = (rows[k].fins[e] - rows[k - 1].fins[e]) / s.controller.period() * kRadToDeg;
      }
    }
    f2.panels.push_back(Panel{std::string(name) + " elevator",
                              "angle [deg]",
                              {Series{name, t, angle, 0}, Series{"command", t, command, 1, true}},
                              {-lim, lim}});
  }
  f2.panels.push_back(
      Panel{"elevator rates",
            "rate [deg/s]",
            {Series{"bow", t, rates[kBow], 0}, Series{"stern", t, rates[kStern], 2}},
            {-rl, rl}});
  if (!report::write_png(f2, dir + "/figures/elevators.png", error)) return false;

  // estimation, when an observer estimates
  if (s.observer.type != ObserverType::kTruth || s.observer.compare) {
    Figure f3;
    f3.title = title + ": state estimation";
    // the errors (error true) show the comparison better than the overlaid states
    auto add = [&](const char* what, const char* unit, int idx, bool error) {
      Panel p;
      p.title = what;
      p.ylabel = unit;
      std::vector<double> truth, est, cmp;
      for (const LogRow& r : rows) {
        const double offset = error ? r.x[idx] : 0.0;
        truth.push_back(r.x[idx]);
        est.push_back(r.x_hat[idx] - offset);
        cmp.push_back(r.x_cmp[idx] - offset);
      }
      if (!error) p.series.push_back(Series{"true", t, truth, 0});
      p.series.push_back(Series{observer, t, est, 1, !error});
      if (s.observer.compare) p.series.push_back(Series{other, t, cmp, 2, !error});
      f3.panels.push_back(p);
    };
    add("heave velocity w (down +)", "w [m/s]", kHeaveVel, false);
    add("pitch rate q (nose-up +)", "q [rad/s]", kPitchRate, false);
    add("heave velocity estimation error", "error [m/s]", kHeaveVel, true);
    add("pitch rate estimation error", "error [rad/s]", kPitchRate, true);
    if (!report::write_png(f3, dir + "/figures/estimation.png", error)) return false;
  }

  // wave loads, when there are waves
  if (s.waves.sea.spectrum != ocean::SpectrumType::kNone) {
    Figure f4;
    f4.title = title + ": wave loads on the hull";
    f4.panels.push_back(
        Panel{"heave force (down +)",
              "Z [N]",
              {Series{"Z_wave", t, column(rows, [](const LogRow& r) { return r.wave[0]; })}}});
    f4.panels.push_back(
        Panel{"pitch moment (nose-up +)",
              "M [N m]",
              {Series{"M_wave", t, column(rows, [](const LogRow& r) { return r.wave[1]; })}}});
    if (!report::write_png(f4, dir + "/figures/wave_loads.png", error)) return false;
  }
  return true;
}

RunOutcome execute_run(const Scenario& s, const RunOptions& opt) {
  RunOutcome out;
  OutputFailures failures;  // every file is attempted; the failures are thrown at the end
  std::string scenario_yaml;
  const RunModel model = build_run_model(s);

  OutputFile log;
  if (!opt.out_dir.empty()) {
    prepare_run_directory(opt.out_dir);
    // the resolved scenario names the model by its full path, so that the
    // run directory can be re-rendered from anywhere
    Scenario resolved = s;
    if (s.plant.type == PlantType::kMujoco) {
      resolved.plant.model = fs::absolute(s.model_path()).string();
    }
    if (s.controller.type == ControllerType::kPlugin) {
      resolved.controller.plugin.path = fs::absolute(s.plugin_path()).string();
    }
    scenario_yaml = scenario_to_yaml(resolved);
    failures.attempt([&] { write_output_file(opt.out_dir + "/scenario.yaml", scenario_yaml); });
    log.open(opt.out_dir + "/log.csv");
  }

  // plants with something to draw also record the trajectory (their
  // configuration at the render frame rate), so that a video can be made
  // again without re-simulating
  std::unique_ptr<TrajectoryWriter> trajectory;
  ProgressBar bar(opt.progress_label, s.duration, opt.quiet);
  LoopHooks hooks;
  hooks.command = opt.command;
  hooks.on_start = [&](ClosedLoop& loop) {
    // the header names the columns of the plant actually built
    if (log.is_open()) log.write(log_csv_header(loop.plant().log_columns()));
    const int nq = static_cast<int>(loop.plant().configuration().size());
    if (opt.out_dir.empty() || nq == 0) return;
    failures.attempt([&] {
      trajectory = std::make_unique<TrajectoryWriter>(opt.out_dir + "/trajectory.csv", s.render.fps,
                                                      nq, scenario_yaml);
    });
    if (!trajectory) return;
    loop.plant().set_substep_hook([&trajectory, &model](const Plant& plant) {
      const double t = plant.time();
      if (!trajectory->due(t)) return;
      const Vector4 x = plant.state();
      const Vector2 fins = plant.fins();
      const Vector2 ref = model.reference(t);
      trajectory->write(t, plant.configuration().data(), x[kDepth], x[kPitch], fins[kBow],
                        fins[kStern], ref[0], ref[1]);
    });
  };
  if (log.is_open()) hooks.on_row = [&](const LogRow& r) { log.write(log_csv_row(r)); };
  hooks.on_progress = [&](double t) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "t = %.1f / %.1f s", t, s.duration);
    bar.update(t, buf);
  };
  out.loop = run_closed_loop(model, hooks);
  bar.finish(out.loop.ok ? "done" : "stopped");
  if (log.is_open()) failures.attempt([&] { log.close(); });
  if (trajectory) failures.attempt([&] { trajectory->close(); });

  out.ok = out.loop.ok;
  out.status = out.loop.status;
  out.metrics = compute_metrics(s, out.loop.rows, out.loop.plant_columns);
  set_wall_time(&out.metrics, out.loop.wall_time_s);
  out.summary = make_summary(s, out.loop, out.metrics);

  if (!opt.out_dir.empty()) {
    std::string timing = "t,solve_time_us\n";
    for (const LogRow& r : out.loop.rows) {
      char buf[64];
      std::snprintf(buf, sizeof buf, "%.10g,%.3f\n", r.t, r.solve_time_us);
      timing += buf;
    }
    failures.attempt([&] { write_output_file(opt.out_dir + "/timing.csv", timing); });
    if (opt.figures) {
      std::string err;
      if (!write_run_figures(s, out.loop.rows, opt.out_dir, &err)) {
        out.summary["figures_error"] = err;
        failures.add(err);
      }
    }
    failures.attempt(
        [&] { write_output_file(opt.out_dir + "/summary.json", out.summary.dump(2) + "\n"); });
    failures.throw_if_any();
  }
  return out;
}

}  // namespace auvdive
