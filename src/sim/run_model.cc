#include "src/sim/run_model.h"

#include <cmath>
#include <exception>

#include "src/plant/paper_model.h"
#include "src/sim/ocean_setup.h"

namespace auvdive {

ObserverType compared_observer(ObserverType type) {
  return type == ObserverType::kFoso ? ObserverType::kRoso : ObserverType::kFoso;
}

RunModel build_run_model(const Scenario& s) {
  RunModel m;
  m.scenario = s;
  m.period = s.controller.period();
  m.steps = std::lround(s.duration / m.period);
  m.x0 = Vector4(s.initial.heave_vel, s.initial.pitch_rate, s.initial.depth, s.initial.pitch);
  m.waves = make_wave_field(s);
  m.reference = [ref = s.reference](double t) { return Vector2(ref.depth_at(t), ref.pitch); };

  // the controllers' and observers' model
  DiveModel design = paper_model();
  if (s.controller.prediction_model == PredictionModel::kLinear) {
    design = design.without_nonlinearity();
  }
  const ActuatorLimits& actuator = s.constraints.actuator;

  m.plant = s.plant.type;
  if (m.plant == PlantType::kPaper) {
    PaperPlantConfig& c = m.paper_plant;
    c.model = paper_model();
    c.limits = actuator;
    c.mapping = s.waves.load_mapping;
    c.load_scale = s.waves.load_scale;
    c.heave_mass = s.vehicle.heave_mass;
    c.pitch_inertia = s.vehicle.pitch_inertia;
    if (!m.waves->is_calm()) c.wave_load = paper_plant_wave_load(s, m.waves);
  } else {
    physics::MujocoPlantConfig& c = m.mujoco_plant;
    c.model_path = s.model_path();
    c.speed = s.vehicle.speed;
    c.step = s.plant.mujoco;
    c.limits = actuator;
    c.perturb = s.perturb;
    c.waves = m.waves;
    // waves.load_scale scales the sea the vehicle feels (kinematics, so
    // the loads follow); the rendered sea is the unscaled WaveField.
    c.wave_scale = s.waves.load_scale;
    c.rudder = s.plant.rudder;
    c.heading = s.controller.heading;
    c.heading_reference = 0.0;  // straight along the course
  }

  m.sensors = s.sensors;

  m.observer = s.observer.design;
  m.observer.type = s.observer.type;
  m.observer.model = design;
  if (s.observer.compare) {
    m.compare_observer = m.observer;
    m.compare_observer->type = compared_observer(s.observer.type);
  }

  // PC-NMOL and NPC share the cost, weights and bounds, and differ only in
  // their prediction; they plan to the pitch bound tightened by the back-off.
  m.controller = s.controller.type;
  m.pid = s.controller.pid;
  m.pid.model = design;
  m.pid.limits = actuator;
  m.pc_nmol = s.controller.predictive;
  m.pc_nmol.model = design;
  m.pc_nmol.horizon.actuator = actuator;
  m.pc_nmol.horizon.outputs = s.constraints.outputs;
  m.pc_nmol.horizon.outputs.pitch_limit -= s.controller.pitch_backoff;
  m.disturbance = s.controller.disturbance;
  m.disturbance.model = design;
  if (m.controller == ControllerType::kPcNmol &&
      m.disturbance.disturbance != DisturbanceModel::kNone) {
    // a design that fails its checks is a bad choice of its keys
    try {
      design_disturbance_observer(m.disturbance);
    } catch (const std::exception& e) {
      throw ScenarioError(s.source + ": controller.disturbance: " + e.what());
    }
  }
  m.npc = s.controller.npc;
  m.npc.model = design;
  m.npc.horizon = m.pc_nmol.horizon;
  m.npc.soft_penalty = m.pc_nmol.soft_penalty;
  if (m.controller == ControllerType::kPlugin) {
    m.plugin.library = PluginLibrary::load(s.plugin_path(), "controller.plugin.path");
    m.plugin.config_json = s.controller.plugin.config;
    m.plugin.period = m.period;
    m.plugin.actuator = actuator;
    m.plugin.outputs = s.constraints.outputs;
    // one instance created and destroyed, so that a configuration the
    // plugin refuses is an input error before any file of the run is written
    PluginController probe(m.plugin, [] { return Vector2::Zero(); });
  }
  return m;
}

}  // namespace auvdive
