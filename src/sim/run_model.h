// The constant half of a run, as MuJoCo's mjModel: everything the closed
// loop needs, built once from a Scenario by build_run_model. Every choice
// is an enum, every component's configuration is complete (models, bounds
// and the sea filled in), and the loop's sizes are declared here. The
// changing half is ClosedLoop (closed_loop.h).
#pragma once

#include <memory>
#include <optional>

#include "controllers/interfaces.h"
#include "src/ocean/wave_field.h"
#include "src/sim/plugin_controller.h"
#include "src/sim/scenario.h"

namespace auvdive {

// The sizes of the depth loop; a plant with more degrees of freedom
// declares its own here.
struct LoopSizes {
  int nx = 4;  // state [w, q, z, theta] (SNAME)
  int nu = 2;  // elevator inputs [bow, stern]
  int ny = 2;  // measurements [depth, pitch]
};

struct RunModel {
  Scenario scenario;  // resolved (names, files, labels, metrics settings)
  LoopSizes sizes;
  double period = 0.1;           // control period Ts [s]
  long steps = 0;                // control periods in the duration (rows = steps + 1)
  Vector4 x0 = Vector4::Zero();  // true initial state
  std::shared_ptr<const ocean::WaveField> waves;  // one realization, shared read-only
  ReferenceFn reference;                          // [depth_ref, pitch_ref](t)

  // The components, each from its own configuration.
  PlantType plant = PlantType::kPaper;
  PaperPlantConfig paper_plant;
  physics::MujocoPlantConfig mujoco_plant;
  SensorConfig sensors;
  ObserverConfig observer;                         // type kTruth: the plant's state
  std::optional<ObserverConfig> compare_observer;  // fed the same data (observer.compare)
  ControllerType controller = ControllerType::kPid;
  PidConfig pid;
  PcNmolConfig pc_nmol;
  DisturbanceObserverConfig disturbance;  // kNone: the paper's PC-NMOL
  NpcConfig npc;
  PluginConfig plugin;  // controller type kPlugin: the loaded library and its configuration
};

// Builds the model of a validated scenario (including its sea, and a
// controller plugin's library, loaded and checked, and its configuration:
// one instance created and destroyed). Throws ScenarioError for a sea the
// ocean module rejects and a plugin that does not load or create; building the parts
// (ClosedLoop) reports an MJCF that does not load.
RunModel build_run_model(const Scenario& s);

// The observer `observer.compare` runs beside the scenario's: FOSO beside
// ROSO or truth, ROSO beside FOSO.
ObserverType compared_observer(ObserverType type);

}  // namespace auvdive
