#include "src/sim/components.h"

#include <sstream>
#include <stdexcept>

#include "controllers/baseline/pid.h"
#include "controllers/mpc/npc.h"
#include "controllers/mpc/pc_nmol.h"
#include "controllers/observer/observer_factory.h"
#include "src/plant/paper_model.h"
#include "src/plant/paper_plant.h"
#include "src/sim/mujoco_setup.h"
#include "src/sim/ocean_setup.h"

namespace auvdive {

namespace {

ActuatorLimits actuator_limits(const Scenario& s) {
  ActuatorLimits l;
  l.bow_limit = s.constraints.bow_limit;
  l.stern_limit = s.constraints.stern_limit;
  l.rate_limit = s.constraints.fin_rate_limit;
  return l;
}

// The bounds the predictive controllers enforce: the scenario's, with the
// pitch bound tightened by controller.pitch_backoff_deg.
OutputLimits output_limits(const Scenario& s) {
  OutputLimits l;
  l.pitch_limit = s.constraints.pitch_limit - s.controller.pitch_backoff;
  l.depth_min = s.constraints.depth_min;
  l.depth_max = s.constraints.depth_max;
  return l;
}

std::unique_ptr<Plant> make_plant(const Scenario& s,
                                  const std::shared_ptr<const ocean::WaveField>& waves) {
  if (s.plant.type == "paper") {
    PaperPlantConfig c;
    c.model = paper_model();
    c.limits = actuator_limits(s);
    c.mapping =
        s.waves.load_mapping == "paper" ? WaveLoadMapping::kPaper : WaveLoadMapping::kPhysical;
    c.load_scale = s.waves.load_scale;
    c.heave_mass = s.vehicle.heave_mass;
    c.pitch_inertia = s.vehicle.pitch_inertia;
    if (waves && !waves->is_calm()) c.wave_load = paper_plant_wave_load(s, waves);
    return std::make_unique<PaperModelPlant>(std::move(c));
  }
  if (s.plant.type == "mujoco") {
    try {
      return make_mujoco_plant(s, waves);
    } catch (const std::invalid_argument& e) {
      // an MJCF that does not load is bad input, like a scenario error
      throw ScenarioError(s.source + ": plant.model: " + e.what());
    }
  }
  throw ScenarioError(s.source + ": plant.type: '" + s.plant.type + "' is not available");
}

std::unique_ptr<Observer> make_loop_observer(const Scenario& s, const std::string& type) {
  if (type == "truth") return std::make_unique<TruthObserver>();
  ObserverConfig c;
  c.type = type;
  c.gain = s.observer.gain;
  c.model = controller_model(s);
  c.lipschitz = s.observer.lipschitz;
  c.initial_estimate =
      Vector4(s.observer.heave_vel, s.observer.pitch_rate, s.observer.depth, s.observer.pitch);
  try {
    return make_observer(c);
  } catch (const std::runtime_error& e) {
    // An infeasible LMI design is a bad choice of observer.lipschitz.
    std::ostringstream os;
    os << s.source << ": observer.lipschitz = " << s.observer.lipschitz << ": " << e.what()
       << "; with the paper's model the LMI designs are feasible up to observer.lipschitz = "
       << kLargestFeasibleLipschitz << " (the default is 0.01)";
    throw ScenarioError(os.str());
  }
}

// The settings PC-NMOL and NPC share (the same cost, weights and bounds),
// so that the two differ only in their prediction model.
template <typename Config>
void set_predictive_settings(const Scenario& s, Config* c) {
  c->model = controller_model(s);
  c->horizon = s.controller.horizon;
  c->control_horizon = s.controller.control_horizon;
  c->output_weight = s.controller.output_weight;
  c->input_weight = s.controller.input_weight;
  c->soft_penalty = s.controller.soft_penalty;
  c->actuator = actuator_limits(s);
  c->outputs = output_limits(s);
  c->period = s.controller.period;
}

std::unique_ptr<Controller> make_controller(const Scenario& s) {
  if (s.controller.type == "pid") {
    PidConfig c;
    c.model = controller_model(s);
    c.limits = actuator_limits(s);
    c.depth_kp = s.controller.pid.depth_kp;
    c.depth_ki = s.controller.pid.depth_ki;
    c.depth_kd = s.controller.pid.depth_kd;
    c.pitch_kp = s.controller.pid.pitch_kp;
    c.pitch_kd = s.controller.pid.pitch_kd;
    c.integral_limit = s.controller.pid.integral_limit;
    return std::make_unique<PidController>(std::move(c));
  }
  if (s.controller.type == "pc-nmol") {
    PcNmolConfig c;
    set_predictive_settings(s, &c);
    parse_qp_solver(s.controller.qp_solver.c_str(), &c.qp_solver);
    parse_linearization(s.controller.linearization.c_str(), &c.linearization);
    c.hildreth_max_iterations = s.controller.hildreth_max_iterations;
    c.hildreth_tolerance = s.controller.hildreth_tolerance;
    c.hildreth_relaxation = s.controller.hildreth_relaxation;
    return std::make_unique<PcNmolController>(std::move(c));
  }
  if (s.controller.type == "npc") {
    // The PC-NMOL cost, weights and bounds; the full model for prediction.
    NpcConfig c;
    set_predictive_settings(s, &c);
    c.max_iterations = s.controller.npc.max_iterations;
    c.max_time = s.controller.npc.max_time;
    c.tolerance = s.controller.npc.tolerance;
    c.force_failure = s.controller.npc.force_failure;
    return std::make_unique<NpcController>(std::move(c));
  }
  throw ScenarioError(s.source + ": controller.type: '" + s.controller.type + "' is not available");
}

}  // namespace

DiveModel controller_model(const Scenario& s) {
  DiveModel m = paper_model();
  if (s.controller.prediction_model == "linear") m = m.without_nonlinearity();
  return m;
}

LoopParts make_loop_parts(const Scenario& s, std::shared_ptr<const ocean::WaveField> waves) {
  LoopParts p;
  p.plant = make_plant(s, waves);
  p.observer = make_loop_observer(s, s.observer.type);
  if (s.observer.compare) {
    const std::string other = s.observer.type == "foso" ? "roso" : "foso";
    p.compare_observer = make_loop_observer(s, other);
  }
  p.controller = make_controller(s);
  return p;
}

}  // namespace auvdive
