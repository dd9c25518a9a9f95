// The Python module `auvdive` (pybind11): a Gymnasium-style environment
// over the steppable closed loop (auvdive.Env), whole runs with the
// built-in controller or a Python callable (auvdive.run) and run
// directories read back (auvdive.load_run). module.cc documents the
// Python API; this header is what its three files share.
//
// Observation layouts (float64, SI units, radians, SNAME: depth down +,
// pitch nose-up +), chosen by Env(..., observation=...):
//   "controller" (default, what a controller may use; 10 values)
//     0 depth_meas  1 pitch_meas      measured (sensor noise included)
//     2 depth_ref   3 pitch_ref       the scenario's reference at t
//     4 w_est  5 q_est  6 z_est  7 theta_est   the observer's estimate
//     8 bow_applied  9 stern_applied  inputs the servos applied over the
//                                     last period (zero after reset)
//   "state" (the full true state; 8 values)
//     0 w  1 q  2 z  3 theta          true heave velocity, pitch rate,
//                                     depth, pitch
//     4 bow  5 stern                  elevator deflections now
//     6 depth_ref  7 pitch_ref
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <string>
#include <vector>

#include "src/sim/closed_loop.h"
#include "src/sim/scenario.h"

namespace auvdive::python {

namespace py = pybind11;

enum class ObservationKind { kController, kState };

// "controller" or "state"; throws std::invalid_argument (ValueError) naming
// the argument for anything else.
ObservationKind observation_kind(const std::string& name);
// The names of the layout's entries, in order.
const std::vector<std::string>& observation_names(ObservationKind kind);
// The observation of the loop's current sample.
py::array_t<double> observation(const ClosedLoop& loop, ObservationKind kind);

// A dict of dotted scenario keys -> values (as `--set key=value`: a str is
// YAML text, bool/int/float/list/dict are written as YAML). None = none.
// Throws TypeError for a key that is not a str or an argument that is not
// a dict.
std::vector<Override> overrides_from(const py::object& overrides);

// An action (bow, stern) [rad] from any sequence or array of two numbers;
// throws py::value_error naming `what` otherwise.
Vector2 action_from(const py::handle& action, const char* what);

// The names of the columns auvdive.run's log has (log.csv's, in order).
std::vector<std::string> log_column_names();

void bind_env(py::module_& m);
void bind_run(py::module_& m);

}  // namespace auvdive::python
