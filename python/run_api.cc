// auvdive.run and auvdive.load_run: a whole run through execute_run (the
// run directory `auvdive run` writes, by the same code) and a run
// directory read back.
#include <pybind11/stl.h>

#include <cstdlib>
#include <filesystem>
#include <memory>
#include <sstream>

#include "python/env.h"
#include "src/sim/run.h"
#include "src/sim/run_directory.h"
#include "src/sim/yaml_input.h"

namespace auvdive::python {
namespace {

using namespace pybind11::literals;

// log.csv's columns from a row, at full precision (log.csv has 10
// significant digits).
struct LogColumn {
  const char* name;
  double (*get)(const LogRow&);
};

const std::vector<LogColumn>& log_columns() {
  static const std::vector<LogColumn> columns{
      {"t", [](const LogRow& r) { return r.t; }},
      {"depth", [](const LogRow& r) { return r.x[kDepth]; }},
      {"pitch", [](const LogRow& r) { return r.x[kPitch]; }},
      {"heave_vel", [](const LogRow& r) { return r.x[kHeaveVel]; }},
      {"pitch_rate", [](const LogRow& r) { return r.x[kPitchRate]; }},
      {"depth_est", [](const LogRow& r) { return r.x_hat[kDepth]; }},
      {"pitch_est", [](const LogRow& r) { return r.x_hat[kPitch]; }},
      {"heave_vel_est", [](const LogRow& r) { return r.x_hat[kHeaveVel]; }},
      {"pitch_rate_est", [](const LogRow& r) { return r.x_hat[kPitchRate]; }},
      {"depth_meas", [](const LogRow& r) { return r.y[0]; }},
      {"pitch_meas", [](const LogRow& r) { return r.y[1]; }},
      {"bow_cmd", [](const LogRow& r) { return r.u_cmd[kBow]; }},
      {"stern_cmd", [](const LogRow& r) { return r.u_cmd[kStern]; }},
      {"bow", [](const LogRow& r) { return r.fins[kBow]; }},
      {"stern", [](const LogRow& r) { return r.fins[kStern]; }},
      {"depth_ref", [](const LogRow& r) { return r.ref[0]; }},
      {"pitch_ref", [](const LogRow& r) { return r.ref[1]; }},
      {"wave_heave_force", [](const LogRow& r) { return r.wave[0]; }},
      {"wave_pitch_moment", [](const LogRow& r) { return r.wave[1]; }},
      {"qp_iterations", [](const LogRow& r) { return static_cast<double>(r.iterations); }},
      {"qp_status", nullptr},  // text
      {"max_violation", [](const LogRow& r) { return r.max_violation; }},
      {"cmp_heave_vel_est", [](const LogRow& r) { return r.x_cmp[kHeaveVel]; }},
      {"cmp_pitch_rate_est", [](const LogRow& r) { return r.x_cmp[kPitchRate]; }},
  };
  return columns;
}

std::vector<std::string> split(const std::string& line, char sep) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  for (std::string cell; std::getline(ss, cell, sep);) out.push_back(cell);
  if (!line.empty() && line.back() == sep) out.emplace_back();
  return out;
}

py::array strings(const std::vector<std::string>& v) {
  return py::module_::import("numpy").attr("array")(py::cast(v), "dtype"_a = "U");
}

py::dict log_dict(const std::vector<LogRow>& rows) {
  py::dict log;
  for (const LogColumn& c : log_columns()) {
    if (!c.get) {
      std::vector<std::string> text;
      for (const LogRow& r : rows) text.emplace_back(solve_status_name(r.status));
      log[c.name] = strings(text);
      continue;
    }
    py::array_t<double> a(static_cast<py::ssize_t>(rows.size()));
    double* d = a.mutable_data();
    for (const LogRow& r : rows) *d++ = c.get(r);
    log[c.name] = a;
  }
  return log;
}

py::object json_to_python(const std::string& text) {
  return py::module_::import("json").attr("loads")(text);
}

// The Python exception a controller raised, kept while the loop stops and
// the files are written, then raised again.
struct ControllerError {
  std::shared_ptr<py::error_already_set> error;
};

py::tuple run(const std::string& scenario_path, const py::object& overrides,
              const py::object& controller, const py::object& out,
              const std::string& observation_layout) {
  const ObservationKind kind = observation_kind(observation_layout);
  if (!controller.is_none() && !PyCallable_Check(controller.ptr())) {
    throw py::type_error(
        "controller: expected None (the scenario's controller) or a callable "
        "controller(obs) -> (bow, stern), got " +
        py::repr(controller).cast<std::string>());
  }
  const Scenario s = load_scenario(scenario_path, overrides_from(overrides));
  RunOptions opt;
  opt.quiet = true;
  opt.progress_label = s.name;
  if (!out.is_none()) opt.out_dir = py::str(out).cast<std::string>();  // str or os.PathLike
  ControllerError failed;
  if (!controller.is_none()) {
    opt.command = [&](const ClosedLoop& loop) -> Vector2 {
      try {
        return action_from(controller(observation(loop, kind)), "controller(obs)");
      } catch (py::error_already_set& e) {
        failed.error = std::make_shared<py::error_already_set>(std::move(e));
      } catch (py::builtin_exception& e) {
        e.set_error();
        failed.error = std::make_shared<py::error_already_set>();
      }
      // the loop stops with the exception's first line as its status
      const std::string what = failed.error->what();
      throw std::runtime_error(what.substr(0, what.find('\n')));
    };
  }
  const RunOutcome outcome = execute_run(s, opt);
  if (failed.error) throw *failed.error;
  return py::make_tuple(json_to_python(outcome.summary.dump()), log_dict(outcome.loop.rows));
}

py::tuple load_run(const py::object& dir_arg) {
  const std::string dir = py::str(dir_arg).cast<std::string>();
  if (!is_run_directory(dir)) {
    throw ScenarioError(dir +
                        ": not a run directory (no scenario.yaml with log.csv or "
                        "summary.json)");
  }
  namespace fs = std::filesystem;
  py::object summary = py::none();
  if (fs::exists(fs::path(dir) / "summary.json")) {
    summary = json_to_python(read_input_file(dir + "/summary.json", "run summary"));
  }
  py::dict log;
  if (!fs::exists(fs::path(dir) / "log.csv")) return py::make_tuple(summary, log);
  const std::string path = dir + "/log.csv";
  std::stringstream text(read_input_file(path, "run log"));
  std::string line;
  std::getline(text, line);
  const std::vector<std::string> names = split(line, ',');
  std::vector<std::vector<std::string>> cells(names.size());
  for (long n = 2; std::getline(text, line); ++n) {
    if (line.empty()) continue;
    const std::vector<std::string> row = split(line, ',');
    if (row.size() != names.size()) {
      throw ScenarioError(path + ": line " + std::to_string(n) + " has " +
                          std::to_string(row.size()) + " cells, the header " +
                          std::to_string(names.size()));
    }
    for (size_t i = 0; i < row.size(); ++i) cells[i].push_back(row[i]);
  }
  for (size_t i = 0; i < names.size(); ++i) {
    std::vector<double> values;
    values.reserve(cells[i].size());
    for (const std::string& c : cells[i]) {
      char* end = nullptr;
      const double v = std::strtod(c.c_str(), &end);
      if (c.empty() || *end != '\0') break;
      values.push_back(v);
    }
    if (values.size() == cells[i].size()) {
      log[py::str(names[i])] =
          py::array_t<double>(static_cast<py::ssize_t>(values.size()), values.data());
    } else {
      log[py::str(names[i])] = strings(cells[i]);
    }
  }
  return py::make_tuple(summary, log);
}

}  // namespace

std::vector<std::string> log_column_names() {
  std::vector<std::string> names;
  for (const LogColumn& c : log_columns()) names.emplace_back(c.name);
  return names;
}

void bind_run(py::module_& m) {
  m.def("run", &run, py::arg("scenario_path"), py::arg("overrides") = py::none(),
        py::arg("controller") = py::none(), py::arg("out") = py::none(),
        py::arg("observation") = "controller",
        R"(Runs a whole scenario -> (summary, log).

controller: None runs the scenario's controller; a callable
controller(obs) -> (bow, stern) [rad] is called once per control period with
the observation of Env's layout `observation` (and logged with qp_status
"external"). An exception it raises stops the run (summary status
"controller failed: ..."), the files are written, and it propagates.
out: a run directory, written as `auvdive run --out` writes it (scenario.yaml,
log.csv, timing.csv, summary.json, figures/, trajectory.csv for MuJoCo);
None writes nothing.
summary: summary.json's content as a dict. log: log.csv's columns as numpy
arrays at full precision (float64; qp_status str).)");
  m.def("load_run", &load_run, py::arg("dir"),
        R"(Reads a run directory back -> (summary, log).

summary: summary.json as a dict (None if the run was killed before writing
it); log: log.csv's columns as numpy arrays (float64, a column with text
such as qp_status as str), as written (10 significant digits).)");
}

}  // namespace auvdive::python
