#include "src/sim/scenario.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "controllers/dive_model/units.h"
#include "src/sim/yaml_input.h"

namespace auvdive {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// kJson: any YAML value, stored as JSON text (controller.plugin.config).
enum class Kind { kDouble, kInt, kInt64, kString, kChoice, kBool, kDepthRef, kJson };

// One scenario key: its dotted path, type, range or choices, and where it
// lives in the Scenario struct.
struct Field {
  std::string path;
  Kind kind;
  std::function<void*(Scenario&)> ref;
  double min = -kInf;  // range of the value as written in the file
  double max = kInf;
  bool min_exclusive = false;
  std::vector<std::string> choices;  // choices: the names, in the order of the enum's values
  double scale = 1.0;                // file value * scale = stored value
  std::string unit;
  std::function<int(Scenario&)> get_choice;        // choices: the stored enum as int
  std::function<void(Scenario&, int)> set_choice;  // choices: store an enum value
  // The name of a choice's value ("" if none matches).
  std::string choice_name(int value) const {
    return value >= 0 && value < static_cast<int>(choices.size()) ? choices[value] : "";
  }
};

#define AUVDIVE_REF(member) [](Scenario& s) -> void* { return &s.member; }

Field real(std::string path, std::function<void*(Scenario&)> ref, double lo, double hi,
           std::string unit, bool lo_exclusive = false) {
  Field f{std::move(path), Kind::kDouble, std::move(ref), lo, hi, lo_exclusive, {}, 1.0,
          std::move(unit)};
  // keys ending in _deg (angles) or _deg_s (angular rates) take degrees
  auto ends_with = [&](const char* suffix) {
    const std::string x(suffix);
    return f.path.size() > x.size() && f.path.compare(f.path.size() - x.size(), x.size(), x) == 0;
  };
  if (ends_with("_deg") || ends_with("_deg_s")) f.scale = kDegToRad;
  return f;
}
Field integer(std::string path, std::function<void*(Scenario&)> ref, double lo, double hi) {
  return Field{std::move(path), Kind::kInt, std::move(ref), lo, hi, false, {}, 1.0, ""};
}
// A key whose value is one of named enum values, stored as the enum; the
// names are given in the order of the enum's values (0, 1, ...).
template <class Enum>
Field choice(std::string path, std::function<void*(Scenario&)> ref,
             std::vector<std::string> names) {
  Field f{std::move(path), Kind::kChoice, ref, -kInf, kInf, false, std::move(names), 1.0, ""};
  f.get_choice = [ref](Scenario& s) { return static_cast<int>(*static_cast<Enum*>(ref(s))); };
  f.set_choice = [ref](Scenario& s, int v) { *static_cast<Enum*>(ref(s)) = static_cast<Enum>(v); };
  return f;
}
Field text(std::string path, std::function<void*(Scenario&)> ref) {
  return Field{std::move(path), Kind::kString, std::move(ref), -kInf, kInf, false, {}, 1.0, ""};
}
Field flag(std::string path, std::function<void*(Scenario&)> ref) {
  return Field{std::move(path), Kind::kBool, std::move(ref), -kInf, kInf, false, {}, 1.0, ""};
}
Field json(std::string path, std::function<void*(Scenario&)> ref) {
  return Field{std::move(path), Kind::kJson, std::move(ref), -kInf, kInf, false, {}, 1.0, ""};
}
// A depth [m] in [lo, hi], or a list of [time, depth] points.
Field depth_points(std::string path, std::function<void*(Scenario&)> ref, double lo, double hi) {
  return Field{std::move(path), Kind::kDepthRef, std::move(ref), lo, hi, false, {}, 1.0, "m"};
}
Field seed(std::string path, std::function<void*(Scenario&)> ref) {
  return Field{std::move(path), Kind::kInt64, std::move(ref), 0, 9.0e15, false, {}, 1.0, ""};
}

const std::vector<Field>& schema() {
  static const std::vector<Field> fields = {
      text("name", AUVDIVE_REF(name)),
      real("duration", AUVDIVE_REF(duration), 0.0, 1e6, "s", true),
      seed("seed", AUVDIVE_REF(seed)),

      choice<PlantType>("plant.type", AUVDIVE_REF(plant.type), {"paper", "mujoco"}),
      text("plant.model", AUVDIVE_REF(plant.model)),
      real("plant.timestep", AUVDIVE_REF(plant.mujoco.timestep), 1e-5, 0.05, "s"),
      choice<physics::MujocoIntegrator>("plant.integrator", AUVDIVE_REF(plant.mujoco.integrator),
                                        {"euler", "rk4", "implicit"}),
      real("plant.wave_update_period", AUVDIVE_REF(plant.mujoco.wave_update_period), 0.0, 0.5, "s"),
      flag("plant.wave_surge_force", AUVDIVE_REF(plant.mujoco.wave_surge_force)),
      real("plant.rudder_limit_deg", AUVDIVE_REF(plant.rudder.limit), 0, 90, "deg", true),
      real("plant.rudder_rate_limit_deg_s", AUVDIVE_REF(plant.rudder.rate_limit), 0, 1000, "deg/s",
           true),
      Field{"plant.max_steps",
            Kind::kInt64,
            AUVDIVE_REF(plant.max_steps),
            1,
            9.0e15,
            false,
            {},
            1.0,
            ""},

      real("vehicle.speed", AUVDIVE_REF(vehicle.speed), 0.0, 10.0, "m/s", true),
      real("vehicle.length", AUVDIVE_REF(vehicle.length), 0.1, 100.0, "m"),
      real("vehicle.diameter", AUVDIVE_REF(vehicle.diameter), 0.01, 10.0, "m"),
      real("vehicle.heave_mass", AUVDIVE_REF(vehicle.heave_mass), 1.0, 1e7, "kg"),
      real("vehicle.pitch_inertia", AUVDIVE_REF(vehicle.pitch_inertia), 1.0, 1e8, "kg m^2"),

      choice<ControllerType>("controller.type", AUVDIVE_REF(controller.type),
                             {"pid", "pc-nmol", "npc", "plugin"}),
      text("controller.plugin.path", AUVDIVE_REF(controller.plugin.path)),
      json("controller.plugin.config", AUVDIVE_REF(controller.plugin.config)),
      real("controller.period", AUVDIVE_REF(controller.predictive.horizon.period), 0.001, 10.0,
           "s"),
      integer("controller.horizon", AUVDIVE_REF(controller.predictive.horizon.horizon), 1, 500),
      integer("controller.control_horizon",
              AUVDIVE_REF(controller.predictive.horizon.control_horizon), 1, 50),
      real("controller.output_weight", AUVDIVE_REF(controller.predictive.horizon.output_weight),
           0.0, 1e9, "", true),
      real("controller.input_weight", AUVDIVE_REF(controller.predictive.horizon.input_weight), 0.0,
           1e9, "", true),
      choice<QpBackend>("controller.qp_solver", AUVDIVE_REF(controller.predictive.qp_solver),
                        {"active-set", "hildreth"}),
      choice<Linearization>("controller.linearization",
                            AUVDIVE_REF(controller.predictive.linearization),
                            {"paper", "taylor", "quasi-lpv"}),
      integer("controller.hildreth_max_iterations",
              AUVDIVE_REF(controller.predictive.hildreth_max_iterations), 1, 1000000),
      real("controller.hildreth_tolerance", AUVDIVE_REF(controller.predictive.hildreth_tolerance),
           0.0, 1.0, "", true),
      real("controller.soft_penalty", AUVDIVE_REF(controller.predictive.soft_penalty), 0.0, 1e12,
           "", true),
      real("controller.hildreth_relaxation", AUVDIVE_REF(controller.predictive.hildreth_relaxation),
           0.0, 1.99, "", true),
      real("controller.pitch_backoff_deg", AUVDIVE_REF(controller.pitch_backoff), 0.0, 90, "deg"),
      choice<PredictionModel>("controller.prediction_model",
                              AUVDIVE_REF(controller.prediction_model), {"paper", "linear"}),
      real("controller.pid.depth_kp", AUVDIVE_REF(controller.pid.depth_kp), 0.0, 1e3, ""),
      real("controller.pid.depth_ki", AUVDIVE_REF(controller.pid.depth_ki), 0.0, 1e3, ""),
      real("controller.pid.depth_kd", AUVDIVE_REF(controller.pid.depth_kd), 0.0, 1e3, ""),
      real("controller.pid.pitch_kp", AUVDIVE_REF(controller.pid.pitch_kp), 0.0, 1e3, ""),
      real("controller.pid.pitch_kd", AUVDIVE_REF(controller.pid.pitch_kd), 0.0, 1e3, ""),
      real("controller.pid.integral_limit", AUVDIVE_REF(controller.pid.integral_limit), 0.0, 1e6,
           "m s"),
      real("controller.heading.kp", AUVDIVE_REF(controller.heading.kp), 0.0, 1e3, ""),
      real("controller.heading.ki", AUVDIVE_REF(controller.heading.ki), 0.0, 1e3, "1/s"),
      real("controller.heading.kd", AUVDIVE_REF(controller.heading.kd), 0.0, 1e3, "s"),
      integer("controller.npc.max_iterations", AUVDIVE_REF(controller.npc.max_iterations), 1,
              100000),
      real("controller.npc.max_time", AUVDIVE_REF(controller.npc.max_time), 0.0, 60.0, "s"),
      real("controller.npc.tolerance", AUVDIVE_REF(controller.npc.tolerance), 0.0, 1.0, "", true),
      flag("controller.npc.force_failure", AUVDIVE_REF(controller.npc.force_failure)),
      choice<DisturbanceModel>("controller.disturbance.model",
                               AUVDIVE_REF(controller.disturbance.disturbance),
                               {"none", "constant", "wave"}),
      real("controller.disturbance.frequency", AUVDIVE_REF(controller.disturbance.wave_frequency),
           0.0, 20.0, "rad/s", true),
      real("controller.disturbance.damping", AUVDIVE_REF(controller.disturbance.wave_damping), 0.0,
           0.99, "", true),
      real("controller.disturbance.state_noise", AUVDIVE_REF(controller.disturbance.state_noise),
           0.0, 1e3, "", true),
      real("controller.disturbance.bias_noise", AUVDIVE_REF(controller.disturbance.bias_noise), 0.0,
           1e3, "", true),
      real("controller.disturbance.wave_noise", AUVDIVE_REF(controller.disturbance.wave_noise), 0.0,
           1e3, "", true),
      real("controller.disturbance.depth_noise", AUVDIVE_REF(controller.disturbance.depth_noise),
           0.0, 10.0, "m", true),
      real("controller.disturbance.pitch_noise_deg",
           AUVDIVE_REF(controller.disturbance.pitch_noise), 0.0, 90.0, "deg", true),
      real("controller.disturbance.pitch_channel_scale",
           AUVDIVE_REF(controller.disturbance.pitch_channel_scale), 0.0, 1e3, "", true),
      real("controller.disturbance.forecast_time",
           AUVDIVE_REF(controller.disturbance.forecast_time), 0.0, 1e3, "s"),
      real("controller.pitch_weight_scale", AUVDIVE_REF(controller.predictive.pitch_weight_scale),
           0.0, 1e6, "", true),

      choice<ObserverType>("observer.type", AUVDIVE_REF(observer.type), {"truth", "roso", "foso"}),
      choice<RosoGainChoice>("observer.gain", AUVDIVE_REF(observer.design.gain), {"lmi", "paper"}),
      real("observer.lipschitz", AUVDIVE_REF(observer.design.lipschitz), 0.0, 1e3, ""),
      real("observer.initial.heave_vel", AUVDIVE_REF(observer.design.initial_estimate[kHeaveVel]),
           -10, 10, "m/s"),
      real("observer.initial.pitch_rate", AUVDIVE_REF(observer.design.initial_estimate[kPitchRate]),
           -10, 10, "rad/s"),
      real("observer.initial.depth", AUVDIVE_REF(observer.design.initial_estimate[kDepth]), -100,
           1000, "m"),
      real("observer.initial.pitch_deg", AUVDIVE_REF(observer.design.initial_estimate[kPitch]), -90,
           90, "deg"),
      flag("observer.compare", AUVDIVE_REF(observer.compare)),

      depth_points("reference.depth", AUVDIVE_REF(reference.depth), -100, 1000),
      real("reference.pitch_deg", AUVDIVE_REF(reference.pitch), -90, 90, "deg"),

      real("constraints.bow_limit_deg", AUVDIVE_REF(constraints.actuator.bow_limit), 0, 90, "deg",
           true),
      real("constraints.stern_limit_deg", AUVDIVE_REF(constraints.actuator.stern_limit), 0, 90,
           "deg", true),
      real("constraints.fin_rate_limit_deg_s", AUVDIVE_REF(constraints.actuator.rate_limit), 0,
           1000, "deg/s", true),
      real("constraints.pitch_limit_deg", AUVDIVE_REF(constraints.outputs.pitch_limit), 0, 90,
           "deg", true),
      real("constraints.depth_min", AUVDIVE_REF(constraints.outputs.depth_min), -100, 1000, "m"),
      real("constraints.depth_max", AUVDIVE_REF(constraints.outputs.depth_max), -100, 1000, "m"),

      real("initial.depth", AUVDIVE_REF(initial.depth), -10, 1000, "m"),
      real("initial.pitch_deg", AUVDIVE_REF(initial.pitch), -90, 90, "deg"),
      real("initial.heave_vel", AUVDIVE_REF(initial.heave_vel), -10, 10, "m/s"),
      real("initial.pitch_rate", AUVDIVE_REF(initial.pitch_rate), -10, 10, "rad/s"),

      real("sensors.depth_noise_std", AUVDIVE_REF(sensors.depth_noise_std), 0, 10, "m"),
      real("sensors.pitch_noise_std_deg", AUVDIVE_REF(sensors.pitch_noise_std), 0, 45, "deg"),
      integer("sensors.delay_steps", AUVDIVE_REF(sensors.delay_steps), 0, 1000),

      choice<ocean::SpectrumType>("waves.spectrum", AUVDIVE_REF(waves.sea.spectrum),
                                  {"none", "pierson-moskowitz", "jonswap"}),
      real("waves.significant_height", AUVDIVE_REF(waves.sea.significant_height), 0, 20, "m"),
      real("waves.peak_period", AUVDIVE_REF(waves.sea.period), 0.5, 60, "s"),
      choice<ocean::PeriodConvention>("waves.period_convention", AUVDIVE_REF(waves.sea.convention),
                                      {"peak", "mean", "zero-crossing"}),
      real("waves.jonswap_gamma", AUVDIVE_REF(waves.sea.jonswap_gamma), 1.0, 10.0, ""),
      real("waves.encounter_angle_deg", AUVDIVE_REF(waves.sea.heading), -360, 360, "deg"),
      integer("waves.components", AUVDIVE_REF(waves.sea.components), 1, 100000),
      real("waves.omega_min", AUVDIVE_REF(waves.sea.omega_min), 0.0, 100, "rad/s", true),
      real("waves.omega_max", AUVDIVE_REF(waves.sea.omega_max), 0.0, 100, "rad/s", true),
      real("waves.drag_coefficient", AUVDIVE_REF(waves.drag_coefficient), 0, 10, ""),
      real("waves.inertia_coefficient", AUVDIVE_REF(waves.inertia_coefficient), 0, 10, ""),
      seed("waves.seed", AUVDIVE_REF(waves.sea.seed)),
      integer("waves.strips", AUVDIVE_REF(waves.strips), 2, 1000),
      choice<WaveLoadMapping>("waves.load_mapping", AUVDIVE_REF(waves.load_mapping),
                              {"physical", "paper"}),
      real("waves.load_scale", AUVDIVE_REF(waves.load_scale), 0, 1e3, ""),

      real("perturb.mass", AUVDIVE_REF(perturb.mass), 0.1, 10, "", true),
      real("perturb.buoyancy", AUVDIVE_REF(perturb.buoyancy), 0.1, 10, "", true),
      real("perturb.added_mass", AUVDIVE_REF(perturb.added_mass), 0.0, 10, ""),
      real("perturb.drag", AUVDIVE_REF(perturb.drag), 0.0, 10, ""),
      real("perturb.lift", AUVDIVE_REF(perturb.lift), 0.0, 10, ""),
      real("perturb.fin_area", AUVDIVE_REF(perturb.fin_area), 0.0, 10, ""),
      real("perturb.cg_x", AUVDIVE_REF(perturb.cg_x), -2, 2, "m"),
      real("perturb.cg_z", AUVDIVE_REF(perturb.cg_z), -1, 1, "m"),
      real("perturb.bg", AUVDIVE_REF(perturb.bg), 0.0, 10, "", true),
      real("perturb.rudder_area", AUVDIVE_REF(perturb.rudder_area), 0.0, 10, ""),
      real("perturb.roll_damping", AUVDIVE_REF(perturb.roll_damping), 0.0, 10, ""),

      real("metrics.settling_band", AUVDIVE_REF(metrics.settling_band), 0, 100, "m", true),
      real("metrics.steady_start", AUVDIVE_REF(metrics.steady_start), 0, 1e6, "s"),

      integer("render.fps", AUVDIVE_REF(render.fps), 1, 240),
      integer("render.width", AUVDIVE_REF(render.width), 16, 7680),
      integer("render.height", AUVDIVE_REF(render.height), 16, 4320),
      choice<RenderCamera>("render.camera", AUVDIVE_REF(render.camera),
                           {"profile", "side", "chase", "below", "above"}),
      flag("render.frames", AUVDIVE_REF(render.frames)),
  };
  return fields;
}

#undef AUVDIVE_REF

std::string fmt(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.15g", v);
  return buf;
}

std::string range_text(const Field& f, const char* noun) {
  std::ostringstream os;
  os << noun;
  const bool lo = std::isfinite(f.min), hi = std::isfinite(f.max);
  if (lo && hi) {
    os << " in " << (f.min_exclusive ? "(" : "[") << fmt(f.min) << ", " << fmt(f.max) << "]";
  } else if (lo) {
    os << (f.min_exclusive ? " > " : " >= ") << fmt(f.min);
  }
  if (!f.unit.empty()) os << " " << f.unit;
  return os.str();
}

bool in_range(const Field& f, double v) {
  if (!std::isfinite(v)) return false;
  if (f.min_exclusive ? v <= f.min : v < f.min) return false;
  return v <= f.max;
}

// A plain YAML scalar as JSON: a number, boolean or null if it reads as
// one, else a string.
nlohmann::json plain_scalar_json(const std::string& v) {
  if (!v.empty()) {
    char* end = nullptr;
    const double x = std::strtod(v.c_str(), &end);
    if (*end == '\0' && std::isfinite(x)) return x;
  }
  if (v == "true") return true;
  if (v == "false") return false;
  if (v == "null" || v == "~") return nullptr;
  return v;
}

// A YAML value as JSON: plain scalars that read as numbers, booleans or
// null become those, quoted (or tagged) scalars and other plain ones strings.
nlohmann::json yaml_to_json(const YAML::Node& n) {
  switch (n.Type()) {
    case YAML::NodeType::Map: {
      nlohmann::json j = nlohmann::json::object();
      for (auto it = n.begin(); it != n.end(); ++it) {
        j[it->first.as<std::string>()] = yaml_to_json(it->second);
      }
      return j;
    }
    case YAML::NodeType::Sequence: {
      nlohmann::json j = nlohmann::json::array();
      for (const auto& e : n) j.push_back(yaml_to_json(e));
      return j;
    }
    case YAML::NodeType::Scalar:
      // plain: not quoted, no tag
      return n.Tag() == "?" ? plain_scalar_json(n.Scalar()) : nlohmann::json(n.Scalar());
    default:
      return nullptr;
  }
}

YAML::Node json_to_yaml(const nlohmann::json& j) {
  if (j.is_object()) {
    YAML::Node n(YAML::NodeType::Map);
    for (const auto& [k, v] : j.items()) n[k] = json_to_yaml(v);
    return n;
  }
  if (j.is_array()) {
    YAML::Node n(YAML::NodeType::Sequence);
    for (const auto& v : j) n.push_back(json_to_yaml(v));
    return n;
  }
  if (j.is_number()) return YAML::Node(fmt(j.get<double>()));
  if (j.is_boolean()) return YAML::Node(j.get<bool>() ? "true" : "false");
  if (j.is_null()) return YAML::Node(YAML::NodeType::Null);
  YAML::Node n(j.get<std::string>());
  // a string that would read back as a number, boolean or null: tagged !!str
  if (!plain_scalar_json(j.get<std::string>()).is_string()) n.SetTag("tag:yaml.org,2002:str");
  return n;
}

void read_field(const Field& f, const YAML::Node& n, Scenario& s, const std::string& source) {
  void* p = f.ref(s);
  double v = 0;
  switch (f.kind) {
    case Kind::kDouble: {
      if (!read_number(n, &v) || !in_range(f, v)) {
        fail_expected(source, f.path, range_text(f, "a number"), n);
      }
      *static_cast<double*>(p) = v * f.scale;
      break;
    }
    case Kind::kInt:
    case Kind::kInt64: {
      if (!read_number(n, &v) || v != std::floor(v) || !in_range(f, v)) {
        fail_expected(source, f.path, range_text(f, "an integer"), n);
      }
      if (f.kind == Kind::kInt) {
        *static_cast<int*>(p) = static_cast<int>(v);
      } else {
        *static_cast<std::int64_t*>(p) = static_cast<std::int64_t>(v);
      }
      break;
    }
    case Kind::kString:
      if (!n.IsScalar()) fail_expected(source, f.path, "a string", n);
      *static_cast<std::string*>(p) = n.Scalar();
      break;
    case Kind::kChoice: {
      const auto it = n.IsScalar() ? std::find(f.choices.begin(), f.choices.end(), n.Scalar())
                                   : f.choices.end();
      if (it == f.choices.end()) {
        std::string what = "one of";
        for (const auto& c : f.choices) what += " '" + c + "'";
        fail_expected(source, f.path, what, n);
      }
      f.set_choice(s, static_cast<int>(it - f.choices.begin()));
      break;
    }
    case Kind::kBool:
      if (!read_bool(n, static_cast<bool*>(p))) fail_expected(source, f.path, "true or false", n);
      break;
    case Kind::kJson:
      if (!n.IsMap()) fail_expected(source, f.path, "a mapping", n);
      *static_cast<std::string*>(p) = yaml_to_json(n).dump();
      break;
    case Kind::kDepthRef: {
      auto& pts = *static_cast<std::vector<std::pair<double, double>>*>(p);
      pts.clear();
      if (read_number(n, &v)) {
        if (!in_range(f, v)) fail_expected(source, f.path, range_text(f, "a depth"), n);
        pts.push_back({0.0, v});
        break;
      }
      const std::string what = "a depth in metres or a list of [time, depth] points";
      if (!n.IsSequence() || n.size() == 0) fail_expected(source, f.path, what, n);
      for (size_t i = 0; i < n.size(); ++i) {
        const YAML::Node& pt = n[i];
        const std::string key = f.path + "[" + std::to_string(i) + "]";
        if (!pt.IsSequence() || pt.size() != 2)
          fail_expected(source, key, "a [time, depth] pair", pt);
        double t = 0, d = 0;
        const bool ok_t = read_number(pt[0], &t), ok_d = read_number(pt[1], &d);
        if (!ok_t || !std::isfinite(t) || t < 0) fail_expected(source, key, "a time >= 0 s", pt[0]);
        if (!ok_d || !in_range(f, d)) fail_expected(source, key, range_text(f, "a depth"), pt[1]);
        if (!pts.empty() && t <= pts.back().first) {
          fail_expected(source, key, "times in increasing order", pt[0]);
        }
        pts.push_back({t, d});
      }
      break;
    }
  }
}

// Keys valid directly under `prefix` ("" for the top), for messages.
std::string keys_under(const std::string& prefix) {
  std::set<std::string> keys;
  for (const Field& f : schema()) {
    if (f.path.compare(0, prefix.size(), prefix) != 0) continue;
    const std::string rest = f.path.substr(prefix.size());
    keys.insert(rest.substr(0, rest.find('.')));
  }
  std::string out;
  for (const auto& k : keys) out += (out.empty() ? "" : ", ") + k;
  return out;
}

const Field* find_field(const std::string& path) {
  for (const Field& f : schema()) {
    if (f.path == path) return &f;
  }
  return nullptr;
}

// The mapping key (Kind::kJson) that `path` names a key inside of
// (controller.plugin.config.gain), or nullptr.
const Field* json_field_above(const std::string& path) {
  for (const Field& f : schema()) {
    if (f.kind == Kind::kJson && path.compare(0, f.path.size() + 1, f.path + ".") == 0) return &f;
  }
  return nullptr;
}

bool is_prefix(const std::string& path) {
  const std::string p = path + ".";
  for (const Field& f : schema()) {
    if (f.path.compare(0, p.size(), p) == 0) return true;
  }
  return false;
}

// The --set texts by key path: their values are blamed on the option, not
// on a line of the file.
using OverrideTexts = std::map<std::string, std::string>;

void walk(const YAML::Node& map, const std::string& prefix, Scenario& s, const std::string& source,
          const OverrideTexts& overridden) {
  for (auto it = map.begin(); it != map.end(); ++it) {
    const std::string key = it->first.as<std::string>();
    const std::string path = prefix.empty() ? key : prefix + "." + key;
    if (const Field* f = find_field(path)) {
      const auto o = overridden.find(path);
      read_field(*f, it->second, s, o == overridden.end() ? source : o->second);
    } else if (is_prefix(path)) {
      if (!it->second.IsMap())
        fail_expected(source, path, "a mapping of " + keys_under(path + "."), it->second);
      walk(it->second, path, s, source, overridden);
    } else {
      fail_unknown(source, path, it->first, keys_under(prefix.empty() ? "" : prefix + "."));
    }
  }
}

void check(bool ok, const std::string& source, const std::string& msg) {
  if (!ok) throw ScenarioError(source + ": " + msg);
}

// The number of physics steps against plant.max_steps.
void check_step_budget(const Scenario& s, const std::string& src) {
  const bool paper = s.plant.type == PlantType::kPaper;
  const double step = paper ? s.controller.period() : s.plant.mujoco.timestep;
  const double steps = std::ceil(s.duration / step - 1e-9);
  if (steps <= static_cast<double>(s.plant.max_steps)) return;
  std::ostringstream os;
  os << "duration = " << fmt(s.duration) << " s at "
     << (paper ? "controller.period" : "plant.timestep") << " = " << fmt(step) << " s is "
     << fmt(steps) << " physics steps, more than plant.max_steps = " << s.plant.max_steps
     << "; shorten duration, lengthen " << (paper ? "controller.period" : "plant.timestep")
     << " or raise plant.max_steps";
  throw ScenarioError(src + ": " + os.str());
}

// Checks that involve more than one key.
void validate(const Scenario& s, const std::string& src) {
  const OutputLimits& out = s.constraints.outputs;
  const HorizonSpec& h = s.controller.predictive.horizon;
  const double Ts = s.controller.period();
  check(out.depth_min < out.depth_max, src,
        "constraints.depth_min must be below constraints.depth_max");
  check(s.controller.pitch_backoff < out.pitch_limit, src,
        "controller.pitch_backoff_deg must be below constraints.pitch_limit_deg");
  check(h.control_horizon <= h.horizon, src,
        "controller.control_horizon must not exceed controller.horizon");
  check(s.waves.sea.omega_min < s.waves.sea.omega_max, src,
        "waves.omega_min must be below waves.omega_max");
  if (s.plant.type == PlantType::kPaper) {
    check(std::abs(Ts - 0.1) < 1e-12, src,
          "controller.period: the paper plant is the Euler model at Ts = 0.1 s; expected 0.1, "
          "got " +
              fmt(Ts));
  } else {
    const double n = Ts / s.plant.mujoco.timestep;
    check(std::abs(n - std::round(n)) < 1e-6 && std::round(n) >= 1, src,
          "plant.timestep must divide controller.period (" + fmt(s.plant.mujoco.timestep) +
              " into " + fmt(Ts) + ")");
  }
  check_step_budget(s, src);
  if (s.controller.type == ControllerType::kPlugin) {
    check(!s.controller.plugin.path.empty(), src,
          "controller.plugin.path: controller.type plugin needs the path of its shared library");
  }
  if (s.controller.type == ControllerType::kPcNmol || s.controller.type == ControllerType::kNpc) {
    check(std::abs(Ts - 0.1) < 1e-12, src,
          "controller.period: the predictive controllers use the paper's model at Ts = 0.1 s; "
          "expected 0.1, got " +
              fmt(Ts));
  }
}

// Why a --set path names no key: malformed, a group of keys, or an
// unknown name (the first one that is not a key or group, with what is
// valid at its place).
std::string override_path_error(const std::string& path) {
  const std::string head = "--set " + path + ": ";
  if (path.empty() || path.front() == '.' || path.back() == '.' ||
      path.find("..") != std::string::npos) {
    return head + "malformed key path (an empty name before, between or after the dots); " +
           "expected dotted names such as controller.type";
  }
  if (is_prefix(path)) {
    return head + path +
           " is a group of keys, not a value; set one of its keys: " + keys_under(path + ".");
  }
  // The longest leading part that is a group.
  std::string prefix;
  size_t begin = 0;
  while (true) {
    const size_t dot = path.find('.', begin);
    const std::string part = path.substr(begin, dot == std::string::npos ? dot : dot - begin);
    if (dot == std::string::npos || !is_prefix(prefix + part)) {
      const std::string under =
          prefix.empty() ? "the top level" : prefix.substr(0, prefix.size() - 1);
      return head + "unknown key '" + part + "' in " + under +
             "; expected one of: " + keys_under(prefix);
    }
    prefix += part + ".";
    begin = dot + 1;
  }
}

void apply_override(YAML::Node& root, const Override& o, const std::string& source) {
  // The path must name a key of the schema (or one inside a mapping key),
  // so a typo is caught here with the same message as in a file.
  const Field* f = find_field(o.path);
  if (!f) f = json_field_above(o.path);
  if (!f) throw ScenarioError(override_path_error(o.path));
  const YAML::Node value = parse_override_value(o);
  set_yaml_path(root, split_key_path(o.path), value, false,
                source + ": " + o.path + ": cannot set inside a non-mapping value");
}

}  // namespace

double ScenarioReference::depth_at(double t) const {
  const auto& p = depth;
  if (p.empty()) return 0.0;
  if (t <= p.front().first) return p.front().second;
  for (size_t i = 1; i < p.size(); ++i) {
    if (t < p[i].first) {
      const double a = (t - p[i - 1].first) / (p[i].first - p[i - 1].first);
      return p[i - 1].second + a * (p[i].second - p[i - 1].second);
    }
  }
  return p.back().second;
}

namespace {
// A relative path tried against the scenario's directory, then the
// directory above it, then as given.
std::string resolve_input_path(const std::string& path, const std::string& source_dir) {
  std::filesystem::path m(path);
  if (m.is_absolute()) return m.string();
  // Relative paths are tried against the scenario's directory, then the
  // directory above it (scenarios/ sits beside models/), then as given.
  for (const std::filesystem::path& base :
       {std::filesystem::path(source_dir), std::filesystem::path(source_dir).parent_path()}) {
    if (base.empty()) continue;
    const auto candidate = base / m;
    if (std::filesystem::exists(candidate)) return candidate.string();
  }
  return m.string();
}
}  // namespace

std::string Scenario::model_path() const {
  return resolve_input_path(plant.model, source_dir);
}

std::string Scenario::plugin_path() const {
  return resolve_input_path(controller.plugin.path, source_dir);
}

Override parse_override(const std::string& text) {
  const auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0) {
    throw ScenarioError("--set " + text + ": expected key.path=value");
  }
  return Override{text.substr(0, eq), text.substr(eq + 1)};
}

Scenario parse_scenario(const std::string& yaml_text, const std::string& source,
                        const std::vector<Override>& overrides) {
  YAML::Node root = parse_yaml_mapping(yaml_text, source, "scenario keys");
  OverrideTexts overridden;
  for (const Override& o : overrides) {
    apply_override(root, o, source);
    overridden[o.path] = "--set " + o.path + "=" + o.value;
  }

  Scenario s;
  s.source = source;
  s.source_dir = std::filesystem::path(source).parent_path().string();
  walk(root, "", s, source, overridden);
  validate(s, source);
  return s;
}

Scenario with_overrides(const Scenario& base, const std::vector<Override>& overrides,
                        const std::string& source) {
  Scenario s = base;
  for (const Override& o : overrides) {
    const Field* f = find_field(o.path);
    if (const Field* above = f ? nullptr : json_field_above(o.path)) {
      // a key inside the mapping: a.b.c=v sets /b/c of its JSON
      auto* text = static_cast<std::string*>(above->ref(s));
      nlohmann::json j = nlohmann::json::parse(*text);
      std::string pointer;
      std::stringstream ss(o.path.substr(above->path.size() + 1));
      for (std::string p; std::getline(ss, p, '.');) pointer += "/" + p;
      try {
        j[nlohmann::json::json_pointer(pointer)] = yaml_to_json(parse_override_value(o));
      } catch (const nlohmann::json::exception&) {
        throw ScenarioError(source + ": " + o.path + ": cannot set inside a non-mapping value");
      }
      *text = j.dump();
      continue;
    }
    if (!f) {
      const auto dot = o.path.rfind('.');
      const std::string prefix = dot == std::string::npos ? "" : o.path.substr(0, dot + 1);
      throw ScenarioError(source + ": " + o.path +
                          ": unknown key; expected one of: " + keys_under(prefix));
    }
    read_field(*f, parse_override_value(o), s, source);
  }
  validate(s, source);
  return s;
}

std::string choice_name(const std::string& path, int value) {
  const Field* f = find_field(path);
  return f && f->kind == Kind::kChoice ? f->choice_name(value) : std::string();
}

Scenario load_scenario(const std::string& path, const std::vector<Override>& overrides) {
  return parse_scenario(read_input_file(path, "scenario file"), path, overrides);
}

std::string scenario_to_yaml(const Scenario& s_in) {
  Scenario s = s_in;  // the accessors take a mutable reference
  YAML::Node root(YAML::NodeType::Map);
  for (const Field& f : schema()) {
    YAML::Node leaf;
    void* p = f.ref(s);
    switch (f.kind) {
      case Kind::kDouble:
        leaf = fmt(*static_cast<double*>(p) / f.scale);
        break;
      case Kind::kInt:
        leaf = *static_cast<int*>(p);
        break;
      case Kind::kInt64:
        leaf = std::to_string(*static_cast<std::int64_t*>(p));
        break;
      case Kind::kString:
        leaf = *static_cast<std::string*>(p);
        break;
      case Kind::kChoice:
        leaf = f.choice_name(f.get_choice(s));
        break;
      case Kind::kBool:
        leaf = *static_cast<bool*>(p) ? "true" : "false";
        break;
      case Kind::kJson:
        leaf = json_to_yaml(nlohmann::json::parse(*static_cast<std::string*>(p)));
        break;
      case Kind::kDepthRef: {
        const auto& pts = *static_cast<std::vector<std::pair<double, double>>*>(p);
        if (pts.size() == 1 && pts[0].first == 0.0) {
          leaf = fmt(pts[0].second);
        } else {
          leaf = YAML::Node(YAML::NodeType::Sequence);
          for (const auto& [t, d] : pts) {
            YAML::Node pt(YAML::NodeType::Sequence);
            pt.SetStyle(YAML::EmitterStyle::Flow);
            pt.push_back(fmt(t));
            pt.push_back(fmt(d));
            leaf.push_back(pt);
          }
        }
        break;
      }
    }
    set_yaml_path(root, split_key_path(f.path), leaf, false, f.path);
  }
  YAML::Emitter out;
  out << root;
  return std::string(out.c_str()) + "\n";
}

std::vector<std::string> scenario_keys() {
  std::vector<std::string> keys;
  for (const Field& f : schema()) keys.push_back(f.path);
  return keys;
}

}  // namespace auvdive
