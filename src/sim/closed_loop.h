// The closed loop, the changing half of a run (as MuJoCo's mjData):
//
//   Plant -> Sensors -> Observer -> Controller -> Plant
//
// once per control period with a zero-order hold, built from a RunModel
// (run_model.h) and stepped: reset(seed), then step() with the built-in
// controller or step(u) with commands from outside, reading the last
// sample after each. It knows the parts only by their interfaces.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "controllers/interfaces.h"
#include "src/plant/plant.h"
#include "src/sim/run_model.h"
#include "src/sim/sensors.h"

namespace auvdive {

// One row of log.csv: everything at sample k (time t).
struct LogRow {
  double t = 0;
  Vector4 x = Vector4::Zero();      // true state [w, q, z, theta]
  Vector4 x_hat = Vector4::Zero();  // estimate
  Vector2 y = Vector2::Zero();      // measured [depth, pitch]
  Vector2 u_cmd = Vector2::Zero();  // commanded [bow, stern]
  Vector2 fins = Vector2::Zero();   // actual [bow, stern] at t
  Vector2 ref = Vector2::Zero();    // [depth_ref, pitch_ref]
  Vector2 wave = Vector2::Zero();   // [Z, M]
  // The plant's own columns (Plant::log_columns), n_plant of them.
  std::array<double, Plant::kMaxPlantLogColumns> plant{};
  int n_plant = 0;
  Vector4 x_cmp = Vector4::Constant(std::numeric_limits<double>::quiet_NaN());  // compare observer
  Vector2 u_applied = Vector2::Zero();  // applied over [k-1, k) (plant.applied_input())
  SolveStatus status = SolveStatus::kOptimal;
  int iterations = 0;
  double max_violation = 0;
  double solve_time_us = 0;  // wall clock of controller.step (not in log.csv: see timing.csv)
};

class ClosedLoop {
 public:
  // Builds the plant, observers and controller of the model, which must
  // outlive the loop. Throws ScenarioError for an MJCF that does not load
  // and std::runtime_error for a part that fails to build (an infeasible
  // observer design), naming the cause.
  explicit ClosedLoop(const RunModel& model);
  ~ClosedLoop();

  // Back to t = 0: every part reset, the sensor noise seeded by `seed`
  // (reset() uses the scenario's seed), sample 0 measured and estimated.
  void reset(std::uint64_t seed);
  void reset();

  // One control period: the current sample's command from the built-in
  // controller (step()) or from outside (step(u), [bow, stern] rad; logged
  // with status kExternal), then the plant advanced and the next sample
  // measured and estimated. The plant's servos apply the limits and slew
  // to any command. Returns true while the loop can step again; false
  // after the last sample or when it stopped (ok() and status() say why).
  // Never throws for a failure of the physics or a controller.
  bool step();
  bool step(const Vector2& u_cmd);
  // step(u) with u = command(*this), a controller outside the loop that
  // reads current() (the Python module's callables). An exception it
  // throws stops the loop as a failing built-in controller does (status
  // "controller failed: <what> at t = ..."); its wall time is the row's
  // solve_time_us.
  using CommandFn = std::function<Vector2(const ClosedLoop&)>;
  bool step_from(const CommandFn& command);

  bool running() const { return running_; }
  bool ok() const { return status_ == "ok"; }
  const std::string& status() const { return status_; }  // "ok" or why it stopped
  long sample_index() const { return k_; }

  // The sample being decided (measured and estimated, no command yet).
  const LogRow& current() const { return current_; }
  // The completed rows, one per sample from t = 0 (rows().back() is the last sample).
  const std::vector<LogRow>& rows() const { return rows_; }
  std::vector<LogRow> take_rows() { return std::move(rows_); }

  const RunModel& model() const { return model_; }
  Plant& plant() { return *plant_; }
  const Plant& plant() const { return *plant_; }

 private:
  bool decide_and_apply(const ControlOutput& out);
  // Times produce() (a ControlOutput) into solve_time_us and applies it; a
  // throw stops the loop with status "controller failed: ...".
  template <typename Produce>
  bool timed_decide(Produce produce);
  void measure_and_estimate();
  void stop(const std::string& why);

  const RunModel& model_;
  std::unique_ptr<Plant> plant_;
  std::unique_ptr<Observer> observer_, compare_observer_;
  std::unique_ptr<Controller> controller_;
  std::unique_ptr<Sensors> sensors_;
  long k_ = 0;
  bool running_ = false;
  std::string status_ = "ok";
  LogRow current_;
  std::vector<LogRow> rows_;
};

struct LoopResult {
  bool ok = true;
  std::string status = "ok";  // "ok" or the reason the run stopped
  std::vector<LogRow> rows;
  // The names of the rows' plant values (Plant::log_columns, at most
  // Plant::kMaxPlantLogColumns), in order.
  std::vector<std::string> plant_columns;
  double wall_time_s = 0;
};

struct LoopHooks {
  // Called with each row as soon as it is complete (to stream log.csv).
  std::function<void(const LogRow&)> on_row;
  // Called after each control period with the simulated time (progress).
  std::function<void(double t)> on_progress;
  // Called once the parts are built, before the first sample (e.g. to
  // install a plant sub-step hook).
  std::function<void(ClosedLoop&)> on_start;
  // When set, each sample's command comes from here (ClosedLoop::step_from)
  // instead of the built-in controller.
  ClosedLoop::CommandFn command;
};

// Builds a ClosedLoop, resets it and steps it with the built-in
// controller (or hooks.command) to the end of the duration (a loop over
// step()).
LoopResult run_closed_loop(const RunModel& model, const LoopHooks& hooks = {});

}  // namespace auvdive
