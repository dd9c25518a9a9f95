// auvdive waves SCENARIO.yaml [--duration S] [--out DIR] [--set key=value]...
//
// The scenario's sea and what it does to the hull, without a controller:
// the vehicle runs at vehicle.speed along its course at a fixed depth
// (the deeper of initial.depth and the last depth reference) and level.
//
//   waves.csv   t, elevation (at the vehicle), wave_heave_force,
//               wave_pitch_moment at the control period (the load the
//               paper plant is given, before its mapping and load_scale)
//   waves.json  the discretized sea (m0, band) and what one realization
//               gives (hs_estimate, realized_peak_period from an hour at a
//               fixed point), and the load statistics
//   figures/wave_loads.png     force and moment over time (paper Fig. 3)
//   figures/wave_spectrum.png  target spectrum against the realized one
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>

#include "src/app/commands.h"
#include "src/ocean/realized_spectrum.h"
#include "src/ocean/wave_probe.h"
#include "src/report/output_file.h"
#include "src/report/plot.h"
#include "src/sim/ocean_setup.h"
#include "src/sim/run_directory.h"
#include "src/sim/scenario.h"

namespace auvdive::app {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

struct WavesArgs {
  std::string scenario;
  double duration = -1.0;  // < 0: the scenario's
  std::string out;
  std::vector<std::string> sets;
};

// The fixed-point record for the realized spectrum: at least an hour.
constexpr double kRecordDuration = 3600.0;
constexpr double kRecordStep = 0.25;  // Nyquist 12.6 rad/s, well above the band
constexpr int kWelchSegment = 512;    // 128 s: bins of 0.049 rad/s

json number(double v) {
  return std::isfinite(v) ? json(v) : json(nullptr);
}

// The machine's physical memory [bytes] (a conservative 1 GB if unknown).
double physical_memory_bytes() {
  const long pages = sysconf(_SC_PHYS_PAGES), page = sysconf(_SC_PAGESIZE);
  return pages > 0 && page > 0 ? static_cast<double>(pages) * static_cast<double>(page) : 1e9;
}

double max_abs(const std::vector<double>& v) {
  double m = 0.0;
  for (double x : v) m = std::max(m, std::abs(x));
  return m;
}

int waves_command(const WavesArgs& a) {
  std::vector<Override> overrides;
  for (const auto& text : a.sets) overrides.push_back(parse_override(text));
  const Scenario s = load_scenario(a.scenario, overrides);
  const double duration = a.duration > 0.0 ? a.duration : s.duration;
  const std::string out =
      a.out.empty() ? default_output_directory(a.scenario, s.name, "waves-") : a.out;

  // The sea and the load the paper plant would be given.
  const auto waves = make_wave_field(s);
  const WaveLoadFn load = paper_plant_wave_load(s, waves);
  const ocean::SeaSpec& spec = s.waves.sea;
  const std::string spectrum = choice_name("waves.spectrum", spec.spectrum);
  const double depth =
      std::max(s.initial.depth, s.reference.depth.empty() ? 0.0 : s.reference.depth.back().second);
  const double speed = s.vehicle.speed;
  const double period = s.controller.period();

  // What the records below hold in memory: four series at the control
  // period and the fixed-point record. Refuse what cannot fit (half of the
  // machine's memory) instead of growing until the system kills us.
  const double series_rows = std::floor(duration / period + 1e-9) + 1.0;
  const double record_rows = std::round(std::max(kRecordDuration, duration) / kRecordStep);
  const double needed = (4.0 * series_rows + record_rows) * sizeof(double);
  const double budget = 0.5 * physical_memory_bytes();
  if (!(needed <= budget)) {
    std::fprintf(stderr,
                 "auvdive waves: --duration %g s would need %.3g GB of memory (%.3g rows at "
                 "controller.period = %g s and %.3g at %g s for the spectrum), more than half of "
                 "this machine's %.3g GB; give a shorter --duration (at most about %.3g s)\n",
                 duration, needed / 1e9, series_rows, period, record_rows, kRecordStep,
                 2.0 * budget / 1e9, duration * budget / needed);
    return 2;
  }

  // The vehicle's record at the control period.
  std::vector<double> t, eta, force, moment;
  const long steps = std::lround(std::floor(duration / period + 1e-9));
  for (long k = 0; k <= steps; ++k) {
    const double tk = k * period;
    const Vector4 x(0.0, 0.0, depth, 0.0);
    const Vector2 zm = load ? load(tk, x) : Vector2::Zero();
    t.push_back(tk);
    eta.push_back(waves->elevation(tk, speed * tk, 0.0));
    force.push_back(zm[0]);
    moment.push_back(zm[1]);
  }

  // An hour (or the duration, if longer) at a fixed point, stepped by the
  // phasor recurrence, for the realized spectrum.
  const double record = std::max(kRecordDuration, duration);
  ocean::WaveProbe probe(waves, {0.0}, {0.0}, {0.0}, 0.0, 0.0, 0.0, kRecordStep);
  std::vector<double> fixed_eta;
  const long record_steps = std::lround(record / kRecordStep);
  for (long k = 0; k < record_steps; ++k) {
    fixed_eta.push_back(probe.kinematics()[0].eta);
    probe.step();
  }
  const ocean::SpectrumEstimate realized =
      ocean::welch_spectrum(fixed_eta, kRecordStep, kWelchSegment);
  const double realized_peak = estimate_peak_frequency(realized);

  // waves.csv
  // every file is attempted; the failures are reported together (exit 1)
  OutputFailures failures;
  failures.attempt([&] { create_output_directory(out); });
  {
    std::string csv = "t,elevation,wave_heave_force,wave_pitch_moment\n";
    char row[160];
    for (std::size_t i = 0; i < t.size(); ++i) {
      std::snprintf(row, sizeof row, "%.10g,%.10g,%.10g,%.10g\n", t[i], eta[i], force[i],
                    moment[i]);
      csv += row;
    }
    failures.attempt([&] { write_output_file((fs::path(out) / "waves.csv").string(), csv); });
  }

  // waves.json
  const ocean::TargetSpectrum target(spec);
  json j;
  j["scenario"] = s.name;
  j["spectrum"] = spectrum;
  j["significant_height"] = spec.significant_height;
  j["period"] = spec.period;
  j["period_convention"] = choice_name("waves.period_convention", spec.convention);
  j["peak_period"] = number(target.peak_period());
  j["heading_deg"] = spec.heading * 180.0 / M_PI;
  j["heading_convention"] = "0 = following sea (waves travel along the course)";
  j["components"] = waves->components().size();
  j["band"] = {spec.omega_min, spec.omega_max};
  j["seed"] = spec.seed;
  j["m0"] = waves->spectral_moment(0);
  j["m0_target"] = spec.significant_height * spec.significant_height / 16.0;
  j["m0_target_in_band"] = target.moment(0, spec.omega_min, spec.omega_max);
  j["hs_discretized"] = 4.0 * std::sqrt(waves->spectral_moment(0));
  j["hs_estimate"] = ocean::significant_height_of(fixed_eta);
  j["realized_peak_period"] = number(realized_peak > 0 ? 2 * M_PI / realized_peak : NAN);
  j["record"] = {{"duration", record},
                 {"dt", kRecordStep},
                 {"welch_segment", kWelchSegment},
                 {"segments", realized.segments},
                 {"point", "fixed, earth (0, 0), at the surface"}};
  j["vehicle"] = {{"depth", depth},
                  {"speed", speed},
                  {"length", s.vehicle.length},
                  {"diameter", s.vehicle.diameter},
                  {"strips", s.waves.strips},
                  {"drag_coefficient", s.waves.drag_coefficient},
                  {"inertia_coefficient", s.waves.inertia_coefficient}};
  j["duration"] = duration;
  j["control_period"] = period;
  j["elevation_std"] = ocean::standard_deviation(eta);
  j["heave_force_std"] = ocean::standard_deviation(force);
  j["pitch_moment_std"] = ocean::standard_deviation(moment);
  j["heave_force_max_abs"] = max_abs(force);
  j["pitch_moment_max_abs"] = max_abs(moment);
  j["load_mapping"] = s.waves.load_mapping;
  j["load_scale"] = s.waves.load_scale;
  failures.attempt(
      [&] { write_output_file((fs::path(out) / "waves.json").string(), j.dump(2) + "\n"); });

  // Figures: the paper's Fig. 3, and the spectra.
  std::string error;
  report::Figure loads;
  char title[200];
  std::snprintf(title, sizeof title, "%s: wave heave force and pitch moment at %.2f m, %.3f m/s",
                s.name.c_str(), depth, speed);
  loads.title = title;
  loads.panels.push_back({"Heave force Z (down +)", "Z [N]", {{"Z_wave", t, force}}, {}, false});
  loads.panels.push_back(
      {"Pitch moment M (nose-up +)", "M [N m]", {{"M_wave", t, moment}}, {}, false});
  loads.panels.push_back({"Elevation at the vehicle", "eta [m]", {{"eta", t, eta}}, {}, false});
  if (!report::write_png(loads, (fs::path(out) / "figures" / "wave_loads.png").string(), &error)) {
    failures.add(error);
  }
  report::Figure spectra;
  spectra.title = s.name + ": target and realized spectra (an hour at a fixed point, Welch)";
  spectra.xlabel = "frequency omega [rad/s]";
  report::Series tgt{"target", {}, {}}, est{"realized", {}, {}};
  const double omega_top = 1.5 * spec.omega_max;
  for (std::size_t i = 1; i < realized.omega.size() && realized.omega[i] <= omega_top; ++i) {
    est.x.push_back(realized.omega[i]);
    est.y.push_back(realized.density[i]);
    tgt.x.push_back(realized.omega[i]);
    tgt.y.push_back(target.density(realized.omega[i]));
  }
  est.dashed = true;
  spectra.panels.push_back({"Spectral density", "S [m^2 s/rad]", {tgt, est}, {}, false});
  // On the log scale, six decades below the target's peak and no lower.
  const double floor = 1e-6 * target.density(target.peak_frequency());
  for (report::Series* series : {&tgt, &est}) {
    for (double& v : series->y) {
      if (!(v > floor)) v = NAN;
    }
  }
  spectra.panels.push_back({"Spectral density (log)", "S [m^2 s/rad]", {tgt, est}, {}, true});
  if (!report::write_png(spectra, (fs::path(out) / "figures" / "wave_spectrum.png").string(),
                         &error)) {
    failures.add(error);
  }
  if (!failures.empty()) {
    for (const std::string& m : failures.messages()) {
      std::fprintf(stderr, "auvdive waves: %s\n", m.c_str());
    }
    return 1;
  }

  if (waves->is_calm()) {
    std::printf("%s: calm sea (waves.spectrum: %s), no wave loads\n  wrote %s\n", s.name.c_str(),
                spectrum.c_str(), out.c_str());
    return 0;
  }
  std::printf(
      "%s: %s sea, Hs %.2f m (realized %.3f m), T0 %.2f s (realized %.2f s), %zu "
      "components over %.2f-%.2f rad/s\n",
      s.name.c_str(), spectrum.c_str(), spec.significant_height, j["hs_estimate"].get<double>(),
      target.peak_period(), realized_peak > 0 ? 2 * M_PI / realized_peak : 0.0,
      waves->components().size(), spec.omega_min, spec.omega_max);
  std::printf("  at %.2f m depth, %.3f m/s: heave force std %.0f N, pitch moment std %.0f N m\n",
              depth, speed, j["heave_force_std"].get<double>(),
              j["pitch_moment_std"].get<double>());
  std::printf("  wrote %s\n", out.c_str());
  return 0;
}

void register_waves(CLI::App& app, int* exit_code) {
  auto args = std::make_shared<WavesArgs>();
  CLI::App* cmd = app.add_subcommand(
      "waves", "Realize the scenario's sea and the wave loads on its hull (paper Fig. 3)");
  cmd->add_option("scenario", args->scenario, "Scenario file (YAML)")->required();
  cmd->add_option("--duration", args->duration, "Length of waves.csv [s] (default: the scenario's)")
      ->check([](const std::string& text) -> std::string {
        char* end = nullptr;
        const double v = std::strtod(text.c_str(), &end);
        if (end == text.c_str() || *end != '\0' || !(v > 0.0) || !std::isfinite(v)) {
          return "expected a positive duration in seconds, got '" + text + "'";
        }
        return "";
      });
  cmd->add_option("--out", args->out, "Output directory (default renders/waves-<scenario name>)");
  add_set_option(cmd, &args->sets);
  cmd->callback([args, exit_code] { *exit_code = waves_command(*args); });
}

const CommandRegistrar kWaves(30, register_waves);

}  // namespace
}  // namespace auvdive::app
