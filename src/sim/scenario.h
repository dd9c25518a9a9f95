// A scenario: every setting of one run, validated, with defaults, in SI
// units (angles in radians; YAML keys ending in _deg take degrees).
//
// Keys are declared once, in the table in scenario.cc; that table drives
// parsing, --set overrides, validation and the resolved scenario.yaml, so
// a key cannot be read in one place and forgotten in another.
#pragma once

#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "controllers/baseline/pid.h"
#include "controllers/mpc/disturbance_observer.h"
#include "controllers/mpc/npc.h"
#include "controllers/mpc/pc_nmol.h"
#include "controllers/observer/observer_factory.h"
#include "src/ocean/wave_field.h"
#include "src/physics/mujoco_plant.h"
#include "src/plant/paper_plant.h"
#include "src/sim/sensors.h"

namespace auvdive {

// A bad scenario (or sweep) file or override: the message names the file,
// the key path and what was expected. The command line exits with 2.
class ScenarioError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// What drives the loop, as the scenario names it ("paper", "mujoco").
enum class PlantType { kPaper, kMujoco };
// kPlugin: a shared library of controllers/controller_plugin.h
// (controller.plugin.*).
enum class ControllerType { kPid, kPcNmol, kNpc, kPlugin };
// The predictive controllers' and observers' model: the paper's, or the
// paper's with g switched off (linear).
enum class PredictionModel { kPaper, kLinear };
enum class RenderCamera { kProfile, kSide, kChase, kBelow, kAbove };

// Each group holds the configuration structs of the components it sets,
// so that a default is written once, where the component is defined. The
// fields a scenario does not set (models, bounds taken from other keys)
// are filled when the run is built (build_run_model).

struct ScenarioPlant {
  PlantType type = PlantType::kPaper;
  std::string model = "models/dolphin_mk2.xml";  // MJCF, relative to the scenario's directory
  physics::MujocoStepSettings mujoco;            // timestep, integrator, wave_update_period
  physics::RudderSettings rudder;                // the 6-DOF model's rudder servo limits
  // Most physics steps a run may take (duration / timestep; the paper plant
  // steps once per control period): a typo such as duration = 1e6 with
  // timestep = 1e-5 is refused instead of running for days. The default,
  // 1e7, is about an hour of the MuJoCo plant on one core.
  std::int64_t max_steps = 10000000;
};

struct ScenarioVehicle {
  double speed = 1.832;           // surge speed [m/s]
  double length = 5.94;           // hull length for the wave loads [m]
  double diameter = 0.99;         // hull diameter [m]
  double heave_mass = 5400.0;     // effective heave mass for the paper plant's wave load [kg]
  double pitch_inertia = 8900.0;  // effective pitch inertia for the paper plant [kg m^2]
};

// A controller plugin (controller.type: plugin).
struct ScenarioPlugin {
  std::string path;           // the shared library, relative to the scenario's directory
  std::string config = "{}";  // controller.plugin.config (any mapping) as JSON text
};

struct ScenarioController {
  ControllerType type = ControllerType::kPid;
  ScenarioPlugin plugin;
  // PC-NMOL's settings: the horizon (controller.period is its period, the
  // loop's control period for every controller), weights, QP backend,
  // linearization, Hildreth's cap and the soft penalty. NPC uses the same
  // horizon, weights and penalty (the two differ in their prediction).
  // The testbed's Hildreth over-relaxes (SOR omega 1.7 brought the fewest
  // QPs of the paper scenario to the cap); the library keeps the paper's 1.
  PcNmolConfig predictive{.hildreth_relaxation = 1.7};
  NpcConfig npc;  // its solver settings: max_iterations, max_time, tolerance, force_failure
  PidConfig pid;  // its gains
  // The 6-DOF model's heading hold on the rudder (controller.heading.*);
  // the vertical-plane plants have no rudder and ignore it.
  HeadingPidConfig heading;
  // PC-NMOL's disturbance model (controller.disturbance.*): none (the
  // paper's), or an augmented observer's estimate of the wave load used in
  // the prediction (controllers/mpc/offset_free_pc_nmol.h). Other
  // controller types ignore it.
  DisturbanceObserverConfig disturbance;
  // The predictive controllers constrain |pitch| <= pitch_limit - backoff
  // (constraint tightening: a margin for the physics not being the model);
  // the metrics keep the true limit.
  double pitch_backoff = 0.0;
  PredictionModel prediction_model = PredictionModel::kPaper;

  double period() const { return predictive.horizon.period; }
};

struct ScenarioObserver {
  ObserverType type = ObserverType::kTruth;
  ObserverConfig design;  // gain, Lipschitz constant, initial estimate (observer.initial.*)
  bool compare = false;   // also run the other observer on the same data (Fig. 2)
};

struct ScenarioReference {
  // [time, depth] points, linear in between, held after the last.
  std::vector<std::pair<double, double>> depth = {{0.0, 3.5}};
  double pitch = 0.0;

  // The depth reference at time t.
  double depth_at(double t) const;
};

// The true limits: the servos enforce the actuator's, the metrics count
// both; the predictive controllers plan to them (pitch tightened by the
// back-off).
struct ScenarioConstraints {
  ActuatorLimits actuator;
  OutputLimits outputs;
};

struct ScenarioInitial {
  double depth = 0.0;
  double pitch = 0.0;
  double heave_vel = 0.0;
  double pitch_rate = 0.0;
};

struct ScenarioWaves {
  // The sea (spectrum, Hs, period and its convention, gamma, the encounter
  // angle as the heading, components, band, seed); calm by default.
  ocean::SeaSpec sea{.spectrum = ocean::SpectrumType::kNone};
  // The paper plant's Morison loads on a plain cylinder (the MuJoCo hull's
  // coefficients are the MJCF's).
  double drag_coefficient = 0.65;
  double inertia_coefficient = 1.95;  // Cm = 1 + Ca on the fluid acceleration
  int strips = 16;
  WaveLoadMapping load_mapping = WaveLoadMapping::kPhysical;  // paper plant only
  double load_scale = 1.0;
};

struct ScenarioMetrics {
  double settling_band = 0.05;  // [m]
  double steady_start = 40.0;   // start of the window of depth_rmse_settled [s]
};

struct ScenarioRender {
  int fps = 30;
  int width = 1280;
  int height = 720;
  RenderCamera camera = RenderCamera::kProfile;
  bool frames = false;  // also write frames/frame_NNNNN.png (the video is always made)
};

struct Scenario {
  std::string name = "unnamed";
  double duration = 100.0;
  std::int64_t seed = 1;
  ScenarioPlant plant;
  ScenarioVehicle vehicle;
  ScenarioController controller;
  ScenarioObserver observer;
  ScenarioReference reference;
  ScenarioConstraints constraints;
  ScenarioInitial initial;
  SensorConfig sensors;
  ScenarioWaves waves;
  physics::VehiclePerturbation perturb;  // multiplicative (1 = as modelled) and CG shifts
  ScenarioMetrics metrics;
  ScenarioRender render;

  std::string source;      // the file it came from ("" if built in code)
  std::string source_dir;  // its directory, for relative paths (plant.model)

  // plant.model resolved against the scenario's directory.
  std::string model_path() const;
  // controller.plugin.path resolved the same way.
  std::string plugin_path() const;
};

// One --set override: "a.b.c=value" (value in YAML syntax).
struct Override {
  std::string path;
  std::string value;
};
// Parses "a.b=value"; throws ScenarioError naming the text on bad syntax.
Override parse_override(const std::string& text);

// Reads, overrides and validates a scenario file.
Scenario load_scenario(const std::string& path, const std::vector<Override>& overrides = {});
// The same from YAML text (source names it in messages).
Scenario parse_scenario(const std::string& yaml_text, const std::string& source,
                        const std::vector<Override>& overrides = {});
// The resolved scenario, every key written out, as YAML text.
std::string scenario_to_yaml(const Scenario& s);
// Every key path the schema knows (for documentation and sweeps).
std::vector<std::string> scenario_keys();
// The base with overrides applied and validated, without going through
// YAML text (sweeps build each run this way). Throws ScenarioError naming
// `source` and the key.
Scenario with_overrides(const Scenario& base, const std::vector<Override>& overrides,
                        const std::string& source);

// The name of a choice key's value as scenario files write it:
// choice_name("controller.type", s.controller.type) == "pc-nmol".
std::string choice_name(const std::string& path, int value);
template <class Enum>
std::string choice_name(const std::string& path, Enum value) {
  return choice_name(path, static_cast<int>(value));
}

}  // namespace auvdive
