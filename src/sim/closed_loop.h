// The closed loop: Plant -> Sensors -> Observer -> Controller -> Plant,
// once per control period with a zero-order hold. It knows the parts only
// by their interfaces.
#pragma once

#include <functional>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "controllers/interfaces.h"
#include "src/plant/plant.h"
#include "src/sim/scenario.h"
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
  Vector4 x_cmp = Vector4::Constant(std::numeric_limits<double>::quiet_NaN());  // compare observer
  SolveStatus status = SolveStatus::kOptimal;
  int iterations = 0;
  double max_violation = 0;
  double solve_time_us = 0;  // wall clock of controller.step (not in log.csv: see timing.csv)
};

// The parts of one loop, built from a scenario by make_loop_parts.
struct LoopParts {
  std::unique_ptr<Plant> plant;
  std::unique_ptr<Observer> observer;
  std::unique_ptr<Observer> compare_observer;  // optional: fed the same data
  std::unique_ptr<Controller> controller;
};

struct LoopResult {
  bool ok = true;
  std::string status = "ok";  // "ok" or the reason the run stopped
  std::vector<LogRow> rows;
  double wall_time_s = 0;
};

struct LoopHooks {
  // Called with each row as soon as it is complete (to stream log.csv).
  std::function<void(const LogRow&)> on_row;
  // Called after each control period with the simulated time (progress).
  std::function<void(double t)> on_progress;
};

// Runs the scenario's duration. Never throws for a failure of the physics
// or a controller: the result says why it stopped, rows hold what was done.
LoopResult run_closed_loop(const Scenario& s, LoopParts& parts, const LoopHooks& hooks = {});

// The reference of the scenario as a function of time.
ReferenceFn make_reference(const Scenario& s);

}  // namespace auvdive
