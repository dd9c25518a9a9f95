#include "src/sim/components.h"

#include <stdexcept>

#include "controllers/baseline/pid.h"
#include "src/model/paper_model.h"
#include "src/model/paper_plant.h"

namespace auvdive {

namespace {

ActuatorLimits actuator_limits(const Scenario& s) {
  ActuatorLimits l;
  l.bow_limit = s.constraints.bow_limit;
  l.stern_limit = s.constraints.stern_limit;
  l.rate_limit = s.constraints.fin_rate_limit;
  return l;
}

[[maybe_unused]] OutputLimits output_limits(const Scenario& s) {
  OutputLimits l;
  l.pitch_limit = s.constraints.pitch_limit;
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
    c.mapping = s.waves.load_mapping == "paper" ? WaveLoadMapping::kPaper
                                                : WaveLoadMapping::kPhysical;
    c.load_scale = s.waves.load_scale;
    c.heave_mass = s.vehicle.heave_mass;
    c.pitch_inertia = s.vehicle.pitch_inertia;
    if (waves && !waves->is_calm()) {
      throw ScenarioError(s.source + ": waves.spectrum: waves on the paper plant need the ocean "
                          "module");
    }
    return std::make_unique<PaperModelPlant>(std::move(c));
  }
  throw ScenarioError(s.source + ": plant.type: '" + s.plant.type + "' is not available");
}

std::unique_ptr<Observer> make_observer(const Scenario& s, const std::string& type) {
  if (type == "truth") return std::make_unique<TruthObserver>();
  throw ScenarioError(s.source + ": observer.type: '" + type + "' is not available");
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
  throw ScenarioError(s.source + ": controller.type: '" + s.controller.type +
                      "' is not available");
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
  p.observer = make_observer(s, s.observer.type);
  if (s.observer.compare) {
    const std::string other = s.observer.type == "foso" ? "roso" : "foso";
    p.compare_observer = make_observer(s, other);
  }
  p.controller = make_controller(s);
  return p;
}

}  // namespace auvdive
