// auvdive.Env: one scenario's closed loop stepped from Python, one
// control period per step, with the commands of the caller (ClosedLoop::
// step(u), logged with status "external").
#include "python/env.h"

#include <pybind11/stl.h>

#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>

#include "src/sim/run_model.h"

namespace auvdive::python {

ObservationKind observation_kind(const std::string& name) {
  if (name == "controller") return ObservationKind::kController;
  if (name == "state") return ObservationKind::kState;
  throw std::invalid_argument("observation = '" + name +
                              "': expected 'controller' (measurements, references, the "
                              "observer's estimate, applied inputs) or 'state' (the true state)");
}

const std::vector<std::string>& observation_names(ObservationKind kind) {
  static const std::vector<std::string> controller{
      "depth_meas", "pitch_meas", "depth_ref", "pitch_ref",   "w_est",
      "q_est",      "z_est",      "theta_est", "bow_applied", "stern_applied"};
  static const std::vector<std::string> state{"w",   "q",     "z",         "theta",
                                              "bow", "stern", "depth_ref", "pitch_ref"};
  return kind == ObservationKind::kController ? controller : state;
}

py::array_t<double> observation(const ClosedLoop& loop, ObservationKind kind) {
  const LogRow& r = loop.current();
  if (kind == ObservationKind::kController) {
    py::array_t<double> obs(10);
    double* o = obs.mutable_data();
    o[0] = r.y[0];
    o[1] = r.y[1];
    o[2] = r.ref[0];
    o[3] = r.ref[1];
    for (int i = 0; i < 4; ++i) o[4 + i] = r.x_hat[i];
    o[8] = r.u_applied[kBow];
    o[9] = r.u_applied[kStern];
    return obs;
  }
  py::array_t<double> obs(8);
  double* o = obs.mutable_data();
  for (int i = 0; i < 4; ++i) o[i] = r.x[i];
  o[4] = r.fins[kBow];
  o[5] = r.fins[kStern];
  o[6] = r.ref[0];
  o[7] = r.ref[1];
  return obs;
}

std::vector<Override> overrides_from(const py::object& overrides) {
  std::vector<Override> out;
  if (overrides.is_none()) return out;
  if (!py::isinstance<py::dict>(overrides)) {
    throw py::type_error("overrides: expected a dict of dotted scenario keys to values, got " +
                         py::str(py::type::of(overrides)).cast<std::string>());
  }
  const py::object dumps = py::module_::import("json").attr("dumps");
  for (const auto& [key, value] : overrides.cast<py::dict>()) {
    if (!py::isinstance<py::str>(key)) {
      throw py::type_error("overrides: a key must be a str such as 'controller.type', got " +
                           py::repr(key).cast<std::string>());
    }
    std::string text;
    if (py::isinstance<py::str>(value)) {
      text = value.cast<std::string>();  // YAML text, as after --set key=
    } else if (py::isinstance<py::bool_>(value)) {
      text = value.cast<bool>() ? "true" : "false";
    } else {
      text = dumps(value).cast<std::string>();  // JSON is YAML's flow style
    }
    out.push_back(Override{key.cast<std::string>(), text});
  }
  return out;
}

Vector2 action_from(const py::handle& action, const char* what) {
  // the common cases without a conversion: a float64 array, a tuple or list
  if (py::isinstance<py::array_t<double>>(action)) {
    const auto a = py::reinterpret_borrow<py::array_t<double>>(action);
    if (a.ndim() == 1 && a.shape(0) == 2) return Vector2(a.at(0), a.at(1));
  } else if ((py::isinstance<py::tuple>(action) || py::isinstance<py::list>(action)) &&
             py::len(action) == 2) {
    const auto seq = py::reinterpret_borrow<py::sequence>(action);
    try {
      return Vector2(seq[0].cast<double>(), seq[1].cast<double>());
    } catch (const py::cast_error&) {
    }
  } else {
    try {
      const auto a = py::array_t<double, py::array::forcecast>::ensure(action);
      if (a && a.ndim() == 1 && a.shape(0) == 2) return Vector2(a.at(0), a.at(1));
    } catch (const py::error_already_set&) {
    }
    PyErr_Clear();
  }
  throw py::value_error(std::string(what) +
                        ": expected the elevator commands (bow, stern) in rad, two numbers; got " +
                        py::repr(action).cast<std::string>());
}

namespace {

// A box of float64 values as Gymnasium's spaces.Box describes one.
struct Box {
  py::tuple shape;
  py::object dtype;
  py::array_t<double> low, high;

  Box(py::array_t<double> lo, py::array_t<double> hi)
      : shape(py::make_tuple(lo.size())),
        dtype(py::dtype::of<double>()),
        low(std::move(lo)),
        high(std::move(hi)) {}

  bool contains(const py::object& x) const {
    const auto a = py::array_t<double, py::array::forcecast>::ensure(x);
    if (!a || a.ndim() != 1 || a.shape(0) != low.shape(0)) {
      PyErr_Clear();
      return false;
    }
    for (py::ssize_t i = 0; i < a.shape(0); ++i) {
      if (!(a.at(i) >= low.at(i) && a.at(i) <= high.at(i))) return false;
    }
    return true;
  }
};

py::array_t<double> array_of(std::initializer_list<double> v) {
  py::array_t<double> a(static_cast<py::ssize_t>(v.size()));
  std::copy(v.begin(), v.end(), a.mutable_data());
  return a;
}

template <int N>
py::array_t<double> array_of(const Eigen::Matrix<double, N, 1>& v) {
  py::array_t<double> a(N);
  std::copy(v.data(), v.data() + N, a.mutable_data());
  return a;
}

class Env {
 public:
  Env(const std::string& scenario_path, const py::object& overrides, const std::string& observation,
      double rate_penalty)
      : kind_(observation_kind(observation)), rate_penalty_(rate_penalty) {
    if (!(rate_penalty >= 0) || !std::isfinite(rate_penalty)) {
      throw std::invalid_argument("rate_penalty = " + std::to_string(rate_penalty) +
                                  ": expected a finite number >= 0");
    }
    const Scenario s = load_scenario(scenario_path, overrides_from(overrides));
    model_ = std::make_unique<RunModel>(build_run_model(s));
    loop_ = std::make_unique<ClosedLoop>(*model_);
    const ActuatorLimits& act = model_->scenario.constraints.actuator;
    const OutputLimits& out = model_->scenario.constraints.outputs;
    const double inf = std::numeric_limits<double>::infinity();
    action_space_ = py::cast(Box(array_of({-act.bow_limit, -act.stern_limit}),
                                 array_of({act.bow_limit, act.stern_limit})));
    if (kind_ == ObservationKind::kController) {
      observation_space_ = py::cast(
          Box(array_of({-inf, -inf, -inf, -inf, -inf, -inf, -inf, -inf, -act.bow_limit,
                        -act.stern_limit}),
              array_of({inf, inf, inf, inf, inf, inf, inf, inf, act.bow_limit, act.stern_limit})));
    } else {
      observation_space_ = py::cast(
          Box(array_of({-inf, -inf, -inf, -inf, -act.bow_limit, -act.stern_limit, -inf, -inf}),
              array_of({inf, inf, inf, inf, act.bow_limit, act.stern_limit, inf, inf})));
    }
    const double margin = model_->scenario.vehicle.diameter / 2;
    depth_low_ = out.depth_min - margin;
    depth_high_ = out.depth_max + margin;
  }

  py::tuple reset(const py::object& seed, const py::object& options) {
    ClosedLoop& loop = open_loop("reset");
    if (!options.is_none()) {
      if (!py::isinstance<py::dict>(options)) {
        throw py::type_error("Env.reset: options: expected None or a dict");
      }
      for (const auto& item : options.cast<py::dict>()) {
        throw py::value_error("Env.reset: options: unknown option " +
                              py::repr(item.first).cast<std::string>() +
                              " (Env.reset takes none; set scenario keys with overrides)");
      }
    }
    if (seed.is_none()) {
      loop.reset();
    } else {
      const long long v = seed.cast<long long>();
      if (v < 0)
        throw py::value_error("Env.reset: seed = " + std::to_string(v) + ": expected >= 0");
      loop.reset(static_cast<std::uint64_t>(v));
    }
    done_ = false;
    return py::make_tuple(observation(loop, kind_), info(loop));
  }

  py::tuple step(const py::handle& action) {
    ClosedLoop& loop = open_loop("step");
    if (done_) {
      throw std::runtime_error(
          "Env.step: the episode is over (terminated or truncated) or was never started; call "
          "reset() first");
    }
    const Vector2 u = action_from(action, "Env.step: action");
    const Vector2 before = loop.current().u_applied;
    const bool stepped = loop.step(u);
    const LogRow& r = loop.current();
    const double depth = r.x[kDepth];
    // a stop of the loop (the physics, the observer or a non-finite
    // command) or the true depth out of the band ends the episode;
    // reaching the last sample truncates it
    const bool terminated =
        !stepped || !loop.ok() || !(depth >= depth_low_ && depth <= depth_high_);
    const bool truncated = !terminated && loop.sample_index() == model_->steps;
    done_ = terminated || truncated;
    const double e = depth - r.ref[0];
    const Vector2 rate = (r.u_applied - before) / model_->period;
    const double reward = -e * e - rate_penalty_ * rate.squaredNorm();
    return py::make_tuple(observation(loop, kind_), reward, terminated, truncated, info(loop));
  }

  void close() {
    loop_.reset();
    model_.reset();
  }

  const py::object& action_space() const { return action_space_; }
  const py::object& observation_space() const { return observation_space_; }
  double period() const { return open_model("period").period; }
  long max_episode_steps() const { return open_model("max_episode_steps").steps; }
  std::vector<std::string> names() const { return observation_names(kind_); }
  py::tuple depth_band() const { return py::make_tuple(depth_low_, depth_high_); }

 private:
  ClosedLoop& open_loop(const char* what) {
    if (!loop_) throw std::runtime_error(std::string("Env.") + what + ": the Env is closed");
    return *loop_;
  }
  const RunModel& open_model(const char* what) const {
    if (!model_) throw std::runtime_error(std::string("Env.") + what + ": the Env is closed");
    return *model_;
  }

  static py::dict info(const ClosedLoop& loop) {
    // the keys and "ok" made once (and never freed: no Python object may
    // be destroyed after the interpreter finalizes)
    struct Keys {
      py::str t{"t"}, sample{"sample"}, state{"state"}, fins{"fins"}, u_applied{"u_applied"},
          wave_load{"wave_load"}, status{"status"}, ok{"ok"};
    };
    static const Keys* keys = new Keys;
    const LogRow& r = loop.current();
    py::dict d;
    d[keys->t] = r.t;
    d[keys->sample] = loop.sample_index();
    d[keys->state] = array_of<4>(r.x);
    d[keys->fins] = array_of<2>(r.fins);
    d[keys->u_applied] = array_of<2>(r.u_applied);
    d[keys->wave_load] = array_of<2>(r.wave);
    d[keys->status] = loop.ok() ? keys->ok : py::str(loop.status());
    return d;
  }

  ObservationKind kind_;
  double rate_penalty_;
  std::unique_ptr<RunModel> model_;
  std::unique_ptr<ClosedLoop> loop_;
  py::object action_space_, observation_space_;
  double depth_low_ = 0, depth_high_ = 0;
  bool done_ = true;
};

}  // namespace

void bind_env(py::module_& m) {
  py::class_<Box>(m, "Box", R"(A box of float64 values (Gymnasium's spaces.Box by convention).

shape: tuple; dtype: numpy.float64; low, high: numpy arrays of that shape
(inf where unbounded). contains(x): x has the shape and low <= x <= high.)")
      .def_readonly("shape", &Box::shape)
      .def_readonly("dtype", &Box::dtype)
      .def_readonly("low", &Box::low)
      .def_readonly("high", &Box::high)
      .def("contains", &Box::contains, py::arg("x"))
      .def("__repr__", [](const Box& b) {
        return "Box(low=" + py::repr(b.low).cast<std::string>() +
               ", high=" + py::repr(b.high).cast<std::string>() + ")";
      });

  py::class_<Env>(m, "Env", R"(A scenario's closed loop as a Gymnasium-style environment.

Env(scenario_path, overrides=None, observation="controller", rate_penalty=1.0)

The scenario's plant, sensors and observer run as in `auvdive run`; the
action replaces its controller: (bow, stern) elevator commands [rad] held
for one control period (`period` s). The servos apply the deflection limits
and the rate limit to any command, as for the built-in controllers.

observation: "controller" (10 values: depth_meas, pitch_meas, depth_ref,
pitch_ref, w_est, q_est, z_est, theta_est, bow_applied, stern_applied) or
"state" (8 values: w, q, z, theta, bow, stern, depth_ref, pitch_ref); SI
units, radians, SNAME (depth down +, pitch nose-up +). `observation_names`
lists them.

reward = -(z - depth_ref)^2 - rate_penalty * |(u_applied - u_applied_before) / period|^2
with z the true depth of the new sample and u_applied the inputs the servos
applied over the period (rate_penalty in m^2 s^2 / rad^2).

terminated: the loop stopped (the physics failed, the observer's estimate or
the command was not finite: info["status"] says why) or the true depth left
`depth_band` = [depth_min - diameter/2, depth_max + diameter/2] (a broach
with depth_min = 0: the hull's centre half a diameter above still water).
truncated: the last sample of the scenario's duration was reached
(`max_episode_steps` steps).

info: t [s], sample, state (true w, q, z, theta), fins (deflections now),
u_applied, wave_load (heave force Z [N], pitch moment M [N m]) and status
("ok" or why the loop stopped).)")
      .def(py::init<const std::string&, const py::object&, const std::string&, double>(),
           py::arg("scenario_path"), py::arg("overrides") = py::none(),
           py::arg("observation") = "controller", py::arg("rate_penalty") = 1.0)
      .def("reset", &Env::reset, py::arg("seed") = py::none(), py::arg("options") = py::none(),
           R"(Back to t = 0 -> (obs, info). seed seeds the sensor noise (None: the
scenario's seed); the waves are the scenario's realization (waves.seed).)")
      .def("step", &Env::step, py::arg("action"),
           "One control period with action = (bow, stern) [rad] -> (obs, reward, terminated, "
           "truncated, info).")
      .def("close", &Env::close, "Releases the loop; the Env cannot be used after.")
      .def_property_readonly("action_space", &Env::action_space)
      .def_property_readonly("observation_space", &Env::observation_space)
      .def_property_readonly("observation_names", &Env::names)
      .def_property_readonly("period", &Env::period, "The control period [s].")
      .def_property_readonly("max_episode_steps", &Env::max_episode_steps,
                             "Steps from reset to truncation (duration / period).")
      .def_property_readonly("depth_band", &Env::depth_band,
                             "(low, high) [m]: the true depth outside it terminates.")
      .def("__enter__", [](py::object self) { return self; })
      .def("__exit__", [](Env& e, const py::args&) { e.close(); });
}

}  // namespace auvdive::python
