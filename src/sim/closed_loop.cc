#include "src/sim/closed_loop.h"

#include <chrono>
#include <cmath>
#include <exception>
#include <sstream>

#include "src/plant/paper_plant.h"
#include "src/sim/interrupt.h"

namespace auvdive {

ReferenceFn make_reference(const Scenario& s) {
  const Scenario copy = s;
  return [copy](double t) { return Vector2(copy.depth_ref(t), copy.reference.pitch); };
}

namespace {

std::string at_time(const std::string& what, double t) {
  std::ostringstream os;
  os << what << " at t = " << t << " s";
  return os.str();
}

}  // namespace

LoopResult run_closed_loop(const Scenario& s, LoopParts& parts, const LoopHooks& hooks) {
  using Clock = std::chrono::steady_clock;
  const auto wall_start = Clock::now();
  LoopResult result;

  const double Ts = s.controller.period;
  const long steps = std::lround(s.duration / Ts);
  ActuatorLimits limits;
  limits.bow_limit = s.constraints.bow_limit;
  limits.stern_limit = s.constraints.stern_limit;
  limits.rate_limit = s.constraints.fin_rate_limit;

  const Vector4 x0(s.initial.heave_vel, s.initial.pitch_rate, s.initial.depth, s.initial.pitch);
  const Vector4 x_hat0(s.observer.heave_vel, s.observer.pitch_rate, s.observer.depth,
                       s.observer.pitch);
  Sensors sensors(s.sensors.depth_noise_std, s.sensors.pitch_noise_std, s.sensors.delay_steps,
                  static_cast<std::uint64_t>(s.seed));
  const ReferenceFn reference = make_reference(s);

  parts.plant->reset(x0);
  parts.observer->reset(x_hat0);
  if (parts.compare_observer) parts.compare_observer->reset(x_hat0);
  parts.controller->reset();

  auto stop = [&](const std::string& why) {
    result.ok = false;
    result.status = why;
  };

  Vector2 u_prev = Vector2::Zero();  // applied over the previous period
  result.rows.reserve(static_cast<size_t>(steps) + 1);
  for (long k = 0; k <= steps; ++k) {
    LogRow row;
    row.t = k * Ts;
    row.x = parts.plant->state();
    row.fins = parts.plant->fins();
    row.wave = parts.plant->wave_load();
    row.ref = reference(row.t);

    // measure, estimate, decide
    row.y = sensors.measure(row.x);
    const ObserverSample sample{row.y, row.x};
    row.x_hat = parts.observer->estimate(sample);
    if (parts.compare_observer) row.x_cmp = parts.compare_observer->estimate(sample);

    ControlOutput out;
    bool finite = row.x_hat.allFinite();
    if (finite) {
      ControlInput in{row.t, row.x_hat, u_prev, &reference};
      const auto t0 = Clock::now();
      try {
        out = parts.controller->step(in);
      } catch (const std::exception& e) {
        row.solve_time_us = 0;
        result.rows.push_back(row);
        if (hooks.on_row) hooks.on_row(row);
        stop(at_time(std::string("controller failed: ") + e.what(), row.t));
        break;
      }
      row.solve_time_us = std::chrono::duration<double, std::micro>(Clock::now() - t0).count();
    }
    row.u_cmd = out.u;
    row.status = out.status;
    row.iterations = out.iterations;
    row.max_violation = out.max_violation;
    result.rows.push_back(row);
    if (hooks.on_row) hooks.on_row(row);

    if (!finite) {
      stop(at_time("the observer's estimate is not finite", row.t));
      break;
    }
    if (!out.u.allFinite()) {
      stop(at_time("the controller returned a non-finite elevator command", row.t));
      break;
    }
    if (k == steps) break;
    if (interrupt_requested()) {  // SIGINT/SIGTERM (src/sim/interrupt.h): stop with this row
      stop(kInterruptedStatus);
      break;
    }

    // the input the elevators will follow over [k, k+1) (servo model), fed
    // to the observers and remembered for the controller's rate limits
    const Vector2 u_applied = slew_and_saturate(u_prev, out.u, limits, Ts);
    parts.observer->propagate(u_applied);
    if (parts.compare_observer) parts.compare_observer->propagate(u_applied);
    u_prev = u_applied;

    if (!parts.plant->advance(out.u, Ts)) {
      const std::string why = parts.plant->failure();
      stop(why.empty() ? at_time("the plant failed", row.t + Ts) : why);
      break;
    }
    if (hooks.on_progress) hooks.on_progress(row.t + Ts);
  }
  result.wall_time_s = std::chrono::duration<double>(Clock::now() - wall_start).count();
  return result;
}

}  // namespace auvdive
