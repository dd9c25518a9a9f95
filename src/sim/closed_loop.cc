#include "src/sim/closed_loop.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>
#include <sstream>
#include <stdexcept>

#include "controllers/baseline/pid.h"
#include "controllers/mpc/npc.h"
#include "controllers/mpc/offset_free_pc_nmol.h"
#include "controllers/mpc/pc_nmol.h"
#include "controllers/observer/observer_factory.h"
#include "src/physics/mujoco_plant_6dof.h"
#include "src/plant/paper_plant.h"
#include "src/sim/interrupt.h"
#include "src/sim/plugin_controller.h"

namespace auvdive {
namespace {

using Clock = std::chrono::steady_clock;

std::string at_time(const std::string& what, double t) {
  std::ostringstream os;
  os << what << " at t = " << t << " s";
  return os.str();
}

// Full state feedback: the `truth` observer is fed by the plant.
class PlantStateObserver final : public Observer {
 public:
  explicit PlantStateObserver(const Plant& plant) : plant_(plant) {}
  std::string name() const override { return "truth"; }
  void reset(const Vector4&) override {}
  Vector4 estimate(const Vector2&) override { return plant_.state(); }
  void propagate(const Vector2&) override {}

 private:
  const Plant& plant_;
};

std::unique_ptr<Plant> make_plant(const RunModel& m) {
  if (m.plant == PlantType::kPaper) return std::make_unique<PaperModelPlant>(m.paper_plant);
  try {
    return physics::make_mujoco_plant(m.mujoco_plant);
  } catch (const std::invalid_argument& e) {
    // an MJCF that does not load is bad input, like a scenario error
    throw ScenarioError(m.scenario.source + ": plant.model: " + e.what());
  }
}

std::unique_ptr<Observer> make_loop_observer(const ObserverConfig& c, const Plant& plant,
                                             const std::string& source) {
  if (c.type == ObserverType::kTruth) return std::make_unique<PlantStateObserver>(plant);
  try {
    return make_observer(c);
  } catch (const std::runtime_error& e) {
    // an infeasible LMI design is a bad choice of observer.lipschitz
    std::ostringstream os;
    os << source << ": observer.lipschitz = " << c.lipschitz << ": " << e.what()
       << "; with the paper's model the LMI designs are feasible up to observer.lipschitz = "
       << kLargestFeasibleLipschitz << " (the default is 0.01)";
    throw ScenarioError(os.str());
  }
}

// `measured` gives the measurement of the sample being decided (a
// plugin's input carries it).
std::unique_ptr<Controller> make_controller(const RunModel& m, std::function<Vector2()> measured) {
  switch (m.controller) {
    case ControllerType::kPid:
      return std::make_unique<PidController>(m.pid);
    case ControllerType::kPcNmol:
      if (m.disturbance.disturbance != DisturbanceModel::kNone) {
        return std::make_unique<OffsetFreePcNmolController>(m.pc_nmol, m.disturbance,
                                                            std::move(measured));
      }
      return std::make_unique<PcNmolController>(m.pc_nmol);
    case ControllerType::kNpc:
      return std::make_unique<NpcController>(m.npc);
    case ControllerType::kPlugin:
      return std::make_unique<PluginController>(m.plugin, std::move(measured));
  }
  throw std::logic_error("unknown controller type");
}

}  // namespace

ClosedLoop::ClosedLoop(const RunModel& model)
    : model_(model),
      plant_(make_plant(model)),
      observer_(make_loop_observer(model.observer, *plant_, model.scenario.source)),
      controller_(make_controller(model, [this] { return current_.y; })) {
  if (model.compare_observer) {
    compare_observer_ = make_loop_observer(*model.compare_observer, *plant_, model.scenario.source);
  }
}

ClosedLoop::~ClosedLoop() = default;

void ClosedLoop::reset() {
  reset(static_cast<std::uint64_t>(model_.scenario.seed));
}

void ClosedLoop::reset(std::uint64_t seed) {
  sensors_ = std::make_unique<Sensors>(model_.sensors, seed);
  plant_->reset(model_.x0);
  observer_->reset(model_.observer.initial_estimate);
  if (compare_observer_) compare_observer_->reset(model_.observer.initial_estimate);
  controller_->reset();
  k_ = 0;
  running_ = true;
  status_ = "ok";
  rows_.clear();
  rows_.reserve(static_cast<size_t>(model_.steps) + 1);
  measure_and_estimate();
}

void ClosedLoop::measure_and_estimate() {
  LogRow& row = current_;
  row = LogRow{};
  row.t = k_ * model_.period;
  row.x = plant_->state();
  row.fins = plant_->fins();
  row.u_applied = plant_->applied_input();
  row.wave = plant_->wave_load();
  row.n_plant =
      std::min(static_cast<int>(plant_->log_columns().size()), Plant::kMaxPlantLogColumns);
  if (row.n_plant > 0) plant_->log_values(row.plant.data());
  row.ref = model_.reference(row.t);
  row.y = sensors_->measure(row.x);
  row.x_hat = observer_->estimate(row.y);
  if (compare_observer_) row.x_cmp = compare_observer_->estimate(row.y);
}

void ClosedLoop::stop(const std::string& why) {
  running_ = false;
  status_ = why;
}

bool ClosedLoop::step() {
  if (!running_) return false;
  if (!current_.x_hat.allFinite()) {
    rows_.push_back(current_);
    stop(at_time("the observer's estimate is not finite", current_.t));
    return false;
  }
  const ControlInput in{current_.t, current_.x_hat, current_.u_applied, &model_.reference};
  return timed_decide([&] { return controller_->step(in); });
}

template <typename Produce>
bool ClosedLoop::timed_decide(Produce produce) {
  ControlOutput out;
  const auto t0 = Clock::now();
  try {
    out = produce();
  } catch (const std::exception& e) {
    rows_.push_back(current_);
    stop(at_time(std::string("controller failed: ") + e.what(), current_.t));
    return false;
  }
  current_.solve_time_us = std::chrono::duration<double, std::micro>(Clock::now() - t0).count();
  return decide_and_apply(out);
}

bool ClosedLoop::step(const Vector2& u_cmd) {
  if (!running_) return false;
  ControlOutput out;
  out.u = u_cmd;
  out.status = SolveStatus::kExternal;
  return decide_and_apply(out);
}

bool ClosedLoop::step_from(const CommandFn& command) {
  if (!running_) return false;
  return timed_decide([&] {
    ControlOutput out;
    out.u = command(*this);
    out.status = SolveStatus::kExternal;
    return out;
  });
}

bool ClosedLoop::decide_and_apply(const ControlOutput& out) {
  LogRow& row = current_;
  row.u_cmd = out.u;
  row.status = out.status;
  row.iterations = out.iterations;
  row.max_violation = out.max_violation;
  rows_.push_back(row);
  if (!out.u.allFinite()) {
    stop(at_time("the controller returned a non-finite elevator command", row.t));
    return false;
  }
  if (k_ == model_.steps) {
    running_ = false;
    return false;
  }
  if (interrupt_requested()) {  // SIGINT/SIGTERM (src/sim/interrupt.h): stop with this row
    stop(kInterruptedStatus);
    return false;
  }
  // the plant's servos follow the command; the observers are told what
  // they applied
  if (!plant_->advance(out.u, model_.period)) {
    const std::string why = plant_->failure();
    stop(why.empty() ? at_time("the plant failed", row.t + model_.period) : why);
    return false;
  }
  const Vector2 applied = plant_->applied_input();
  observer_->propagate(applied);
  if (compare_observer_) compare_observer_->propagate(applied);
  ++k_;
  measure_and_estimate();
  return true;
}

LoopResult run_closed_loop(const RunModel& model, const LoopHooks& hooks) {
  ClosedLoop loop(model);
  if (hooks.on_start) hooks.on_start(loop);
  const auto wall_start = Clock::now();  // the loop, not building its parts
  loop.reset();
  size_t emitted = 0;
  auto emit = [&] {
    for (; emitted < loop.rows().size(); ++emitted) {
      if (hooks.on_row) hooks.on_row(loop.rows()[emitted]);
    }
  };
  while (hooks.command ? loop.step_from(hooks.command) : loop.step()) {
    emit();
    if (hooks.on_progress) hooks.on_progress(loop.current().t);
  }
  emit();
  LoopResult result;
  result.ok = loop.ok();
  result.status = loop.status();
  result.rows = loop.take_rows();
  for (const char* c : loop.plant().log_columns()) {
    if (static_cast<int>(result.plant_columns.size()) < Plant::kMaxPlantLogColumns) {
      result.plant_columns.emplace_back(c);
    }
  }
  result.wall_time_s = std::chrono::duration<double>(Clock::now() - wall_start).count();
  return result;
}

}  // namespace auvdive
