#include "src/sim/compare.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "controllers/dive_model/units.h"
#include "src/report/output_file.h"
#include "src/report/plot.h"
#include "src/sim/csv_table.h"
#include "src/sim/metrics.h"

namespace auvdive {

namespace fs = std::filesystem;

namespace {

struct RunData {
  std::string dir, label;
  nlohmann::json summary;
  CsvTable log;
  std::vector<double> solve_us;
};

// The summary keys compare reads, and what each must hold when present.
constexpr const char* kTextKeys[] = {"controller", "observer", "status"};
constexpr const char* kNumberKeys[] = {
    "depth_iae",    "settling_time",  "depth_overshoot", "max_abs_pitch", "bow_travel",
    "stern_travel", "bow_rate_rms",   "stern_rate_rms",  "max_abs_roll",  "roll_rms",
    "heading_rmse", "max_abs_rudder", "rudder_travel"};

// The columns of a 6-DOF plant's metrics: in the table only when a run's
// summary has the key (runs of the vertical-plane plants do not).
struct LateralColumn {
  const char* key;
  const char* header;
  const char* format;
};
constexpr LateralColumn kLateralColumns[] = {{"max_abs_roll", "max abs roll [deg]", "%.2f"},
                                             {"roll_rms", "roll RMS settled [deg]", "%.2f"},
                                             {"heading_rmse", "heading RMSE settled [deg]", "%.2f"},
                                             {"max_abs_rudder", "max abs rudder [deg]", "%.2f"},
                                             {"rudder_travel", "rudder travel [deg]", "%.1f"}};

// Throws std::runtime_error naming the file and key unless the summary is
// an object whose keys above have the right type (or are absent or null).
void check_summary_shape(const nlohmann::json& j, const std::string& file) {
  if (!j.is_object()) {
    throw std::runtime_error(file + ": expected a JSON object of run metrics, got " +
                             std::string(j.type_name()));
  }
  for (const char* key : kTextKeys) {
    if (j.contains(key) && !j[key].is_null() && !j[key].is_string()) {
      throw std::runtime_error(file + ": " + key + ": expected a string, got " +
                               std::string(j[key].type_name()));
    }
  }
  for (const char* key : kNumberKeys) {
    if (j.contains(key) && !j[key].is_null() && !j[key].is_number()) {
      throw std::runtime_error(file + ": " + key + ": expected a number or null, got " +
                               std::string(j[key].type_name()));
    }
  }
}

RunData load_run(const std::string& dir) {
  RunData r;
  r.dir = dir;
  const fs::path summary = fs::path(dir) / "summary.json";
  std::ifstream in(summary);
  if (!in) throw std::runtime_error(dir + ": not a run directory (no summary.json)");
  try {
    in >> r.summary;
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(summary.string() + ": " + e.what());
  }
  check_summary_shape(r.summary, summary.string());
  r.log = read_csv((fs::path(dir) / "log.csv").string());
  const fs::path timing = fs::path(dir) / "timing.csv";
  if (fs::exists(timing)) r.solve_us = read_csv(timing.string()).at("solve_time_us");
  std::string name = fs::path(dir).filename().string();
  if (name.empty()) name = fs::path(dir).parent_path().filename().string();
  r.label = r.summary.value("controller", std::string("?")) + " + " +
            r.summary.value("observer", std::string("?")) + " (" + name + ")";
  return r;
}

std::vector<double> scaled(const std::vector<double>& v, double k) {
  std::vector<double> out(v);
  for (double& x : out) x *= k;
  return out;
}

std::string cell(const nlohmann::json& j, const char* key, double scale, const char* fmt) {
  if (!j.contains(key) || j[key].is_null()) return "n/a";
  char buf[64];
  std::snprintf(buf, sizeof buf, fmt, j[key].get<double>() * scale);
  return buf;
}

std::string number(double v, const char* fmt) {
  if (!std::isfinite(v)) return "n/a";
  char buf[64];
  std::snprintf(buf, sizeof buf, fmt, v);
  return buf;
}

}  // namespace

CompareResult compare_runs(const std::vector<std::string>& run_dirs, const std::string& out_dir) {
  if (run_dirs.empty()) throw std::runtime_error("compare: no run directories given");
  std::vector<RunData> runs;
  for (const auto& d : run_dirs) runs.push_back(load_run(d));
  create_output_directory(out_dir);
  CompareResult result;
  OutputFailures failures;  // each file is attempted; the failures are thrown at the end

  using report::Figure;
  using report::Panel;
  using report::Series;

  // Fig. 4: depth and pitch of every run, with the first run's references
  Figure f4;
  f4.title = "Depth and pitch (paper Fig. 4)";
  Panel depth{"depth (down +)", "depth [m]"}, pitch{"pitch (nose-up +)", "pitch [deg]"};
  for (size_t i = 0; i < runs.size(); ++i) {
    const auto& t = runs[i].log.at("t");
    depth.series.push_back(Series{runs[i].label, t, runs[i].log.at("depth"), int(i)});
    pitch.series.push_back(
        Series{runs[i].label, t, scaled(runs[i].log.at("pitch"), kRadToDeg), int(i)});
  }
  const auto& t0 = runs.front().log.at("t");
  depth.series.push_back(Series{"reference", t0, runs.front().log.at("depth_ref"), 9, true});
  pitch.series.push_back(
      Series{"reference", t0, scaled(runs.front().log.at("pitch_ref"), kRadToDeg), 9, true});
  f4.panels = {depth, pitch};
  auto write_figure = [&](const Figure& f, const std::string& path) {
    std::string err;
    if (report::write_png(f, path, &err)) {
      result.files.push_back(path);
    } else {
      failures.add(err);
    }
  };
  write_figure(f4, out_dir + "/fig4_depth_pitch.png");

  // Fig. 5: bow and stern elevators
  Figure f5;
  f5.title = "Elevator angles (paper Fig. 5)";
  Panel bow{"bow elevator", "angle [deg]"}, stern{"stern elevator", "angle [deg]"};
  for (size_t i = 0; i < runs.size(); ++i) {
    const auto& t = runs[i].log.at("t");
    bow.series.push_back(
        Series{runs[i].label, t, scaled(runs[i].log.at("bow"), kRadToDeg), int(i)});
    stern.series.push_back(
        Series{runs[i].label, t, scaled(runs[i].log.at("stern"), kRadToDeg), int(i)});
  }
  f5.panels = {bow, stern};
  write_figure(f5, out_dir + "/fig5_elevators.png");

  // the metrics table, with the 6-DOF metrics some run has
  std::vector<LateralColumn> lateral;
  for (const LateralColumn& c : kLateralColumns) {
    for (const RunData& r : runs) {
      if (r.summary.contains(c.key)) {
        lateral.push_back(c);
        break;
      }
    }
  }
  std::ostringstream md;
  md << "| run | status | depth IAE [m s] | settling time [s] | overshoot [m] | max abs pitch "
        "[deg] "
        "| bow travel [deg] | stern travel [deg] | bow rate RMS [deg/s] | stern rate RMS [deg/s] ";
  for (const LateralColumn& c : lateral) md << "| " << c.header << " ";
  md << "| solve median [us] | solve p99 [us] |\n";
  md << "|---|---|---|---|---|---|---|---|---|---|";
  for (size_t i = 0; i < lateral.size(); ++i) md << "---|";
  md << "---|---|\n";
  for (const RunData& r : runs) {
    const auto& j = r.summary;
    md << "| " << r.label << " | " << j.value("status", std::string("?")) << " | "
       << cell(j, "depth_iae", 1, "%.2f") << " | " << cell(j, "settling_time", 1, "%.1f") << " | "
       << cell(j, "depth_overshoot", 1, "%.3f") << " | "
       << cell(j, "max_abs_pitch", kRadToDeg, "%.2f") << " | "
       << cell(j, "bow_travel", kRadToDeg, "%.1f") << " | "
       << cell(j, "stern_travel", kRadToDeg, "%.1f") << " | "
       << cell(j, "bow_rate_rms", kRadToDeg, "%.3f") << " | "
       << cell(j, "stern_rate_rms", kRadToDeg, "%.3f") << " | ";
    for (const LateralColumn& c : lateral) md << cell(j, c.key, kRadToDeg, c.format) << " | ";
    md << number(quantile(r.solve_us, 0.5), "%.1f") << " | "
       << number(quantile(r.solve_us, 0.99), "%.1f") << " |\n";
  }
  result.table = md.str();
  const std::string table = out_dir + "/metrics.md";
  failures.attempt([&] {
    write_output_file(table, result.table);
    result.files.push_back(table);
  });
  failures.throw_if_any();
  return result;
}

}  // namespace auvdive
