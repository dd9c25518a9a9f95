// The Python module `auvdive`: Env, run, load_run (env.cc, run_api.cc) and
// the exceptions of the command line's errors.
//
// A scenario error (a bad key or value, a missing file: the command line's
// exit status 2) raises auvdive.ScenarioError, a ValueError with the
// command line's message (it names the file and the key); a file that
// cannot be written raises auvdive.OutputError (an OSError); any other
// failure a RuntimeError.
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <sstream>

#include "python/env.h"
#include "src/report/output_file.h"
#include "src/sim/run.h"

namespace py = pybind11;

PYBIND11_MODULE(auvdive, m) {
  using namespace auvdive;
  m.doc() =
      "auvdive: depth and pitch control of an AUV near the sea surface.\n\n"
      "Env(scenario_path, overrides=None, observation='controller') steps a scenario's closed "
      "loop with your commands; run(scenario_path, overrides=None, controller=None, out=None) "
      "runs a whole scenario (the built-in controller or a callable) and load_run(dir) reads a "
      "run directory back.";
  // log.csv's header and the module's columns are written in two places:
  // refuse to load if they drift apart
  std::vector<std::string> header;
  {
    std::string h = log_csv_header();
    if (!h.empty() && h.back() == '\n') h.pop_back();
    std::stringstream ss(h);
    for (std::string c; std::getline(ss, c, ',');) header.push_back(c);
  }
  if (header != python::log_column_names()) {
    throw std::logic_error("auvdive: the module's log columns differ from log.csv's header");
  }
  m.attr("LOG_COLUMNS") = py::cast(header);
  py::register_exception<ScenarioError>(m, "ScenarioError", PyExc_ValueError);
  py::register_exception<OutputError>(m, "OutputError", PyExc_OSError);
  python::bind_env(m);
  python::bind_run(m);
}
