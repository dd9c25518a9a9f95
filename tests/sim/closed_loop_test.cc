#include "src/sim/closed_loop.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "src/sim/metrics.h"

namespace auvdive {
namespace {

Scenario paper_pid() {
  return parse_scenario("name: t\nplant: {type: paper}\ncontroller: {type: pid}\n", "test.yaml");
}

TEST(ClosedLoop, PidOnThePaperPlantSettlesAndHoldsEveryConstraint) {
  const Scenario s = paper_pid();
  const RunModel model = build_run_model(s);
  const LoopResult r = run_closed_loop(model);
  ASSERT_TRUE(r.ok) << r.status;
  ASSERT_EQ(r.rows.size(), 1001u);
  EXPECT_DOUBLE_EQ(r.rows.front().t, 0.0);
  EXPECT_NEAR(r.rows.back().t, 100.0, 1e-9);
  const Metrics m = compute_metrics(s, r.rows);
  EXPECT_EQ(m.constraint_violations, 0);
  EXPECT_LE(m.settling_time, 40.0);
  EXPECT_LT(m.max_abs_pitch, s.constraints.outputs.pitch_limit);
  EXPECT_LE(m.max_abs_bow_rate, s.constraints.actuator.rate_limit * (1 + 1e-9));
  for (const LogRow& row : r.rows) {
    if (row.t >= 40.0) {
      EXPECT_NEAR(row.x[kDepth], 3.5, 0.05) << "t = " << row.t;
    }
  }
}

TEST(ClosedLoop, SensorNoiseIsSeeded) {
  Scenario s = paper_pid();
  s.duration = 10;
  s.sensors.depth_noise_std = 0.05;
  auto run = [&](std::int64_t seed) {
    s.seed = seed;
    return run_closed_loop(build_run_model(s)).rows;
  };
  const auto a = run(1), b = run(1), c = run(2);
  ASSERT_EQ(a.size(), b.size());
  bool differ = false;
  for (size_t k = 0; k < a.size(); ++k) {
    EXPECT_EQ(a[k].y, b[k].y);
    differ |= a[k].y != c[k].y;
  }
  EXPECT_TRUE(differ);
}

TEST(ClosedLoop, MeasurementDelay) {
  Sensors delayed(SensorConfig{0, 0, 2}, 1);
  EXPECT_EQ(delayed.measure(Vector4(0, 0, 1, 0))[0], 1.0);  // held until filled
  EXPECT_EQ(delayed.measure(Vector4(0, 0, 2, 0))[0], 1.0);
  EXPECT_EQ(delayed.measure(Vector4(0, 0, 3, 0))[0], 1.0);
  EXPECT_EQ(delayed.measure(Vector4(0, 0, 4, 0))[0], 2.0);
}

// Stepping with commands from outside gives the same trajectory as the
// built-in controller when the commands are the ones it produced: the
// loop adds nothing of its own between a command and the plant.
void expect_step_u_reproduces_step(const Scenario& s) {
  const RunModel model = build_run_model(s);
  const LoopResult reference = run_closed_loop(model);
  ASSERT_TRUE(reference.ok) << reference.status;
  ClosedLoop loop(model);
  loop.reset();
  for (const LogRow& row : reference.rows) loop.step(row.u_cmd);
  const std::vector<LogRow>& rows = loop.rows();
  ASSERT_EQ(rows.size(), reference.rows.size());
  EXPECT_FALSE(loop.running());
  EXPECT_TRUE(loop.ok()) << loop.status();
  for (size_t k = 0; k < rows.size(); ++k) {
    const LogRow &a = rows[k], &b = reference.rows[k];
    ASSERT_EQ(a.t, b.t);
    EXPECT_EQ(a.x, b.x) << "t = " << a.t;
    EXPECT_EQ(a.x_hat, b.x_hat) << "t = " << a.t;
    EXPECT_EQ(a.y, b.y) << "t = " << a.t;
    EXPECT_EQ(a.u_cmd, b.u_cmd) << "t = " << a.t;
    EXPECT_EQ(a.fins, b.fins) << "t = " << a.t;
    EXPECT_EQ(a.u_applied, b.u_applied) << "t = " << a.t;
    EXPECT_EQ(a.wave, b.wave) << "t = " << a.t;
    EXPECT_EQ(a.ref, b.ref) << "t = " << a.t;
    EXPECT_EQ(a.status, SolveStatus::kExternal);
  }
}

TEST(ClosedLoop, StepWithOutsideCommandsReproducesTheBuiltInControllerPaperPlant) {
  Scenario s = parse_scenario(
      "name: t\nduration: 30\nplant: {type: paper}\ncontroller: {type: pc-nmol}\n"
      "observer: {type: roso}\nsensors: {depth_noise_std: 0.01}\n"
      "waves: {spectrum: pierson-moskowitz}\n",
      "test.yaml");
  expect_step_u_reproduces_step(s);
}

TEST(ClosedLoop, StepWithOutsideCommandsReproducesTheBuiltInControllerMujocoPlant) {
  Scenario s = parse_scenario(
      "name: t\nduration: 10\nplant: {type: mujoco}\ncontroller: {type: pid}\n"
      "observer: {type: roso}\nwaves: {spectrum: pierson-moskowitz}\n",
      std::string(AUVDIVE_SOURCE_DIR) + "/scenarios/test.yaml");
  expect_step_u_reproduces_step(s);
}

TEST(ClosedLoop, ResetRestartsTheSameRunAndTheSeedChangesOnlyTheNoise) {
  Scenario s = paper_pid();
  s.duration = 5;
  s.sensors.depth_noise_std = 0.02;
  const RunModel model = build_run_model(s);
  ClosedLoop loop(model);
  auto run = [&](std::uint64_t seed) {
    loop.reset(seed);
    while (loop.step()) {
    }
    return loop.rows();
  };
  const auto a = run(7), b = run(7), c = run(8);
  ASSERT_EQ(a.size(), 51u);
  ASSERT_EQ(b.size(), a.size());
  EXPECT_EQ(a.back().x, b.back().x);
  EXPECT_NE(a.back().y, c.back().y);
  EXPECT_EQ(a.front().x, c.front().x);  // same initial state, different noise
}

// The plant reports what its servos were driven with; the observers and the
// controller's rate bounds get exactly that (the loop no longer re-models
// the servos).
TEST(ClosedLoop, AppliedInputIsTheSlewLimitedCommand) {
  Scenario s = paper_pid();
  s.duration = 2;
  const RunModel model = build_run_model(s);
  ClosedLoop loop(model);
  loop.reset();
  const double max_move = s.constraints.actuator.rate_limit * model.period;
  loop.step(Vector2(0.5, -0.5));  // far beyond one period's move
  const Vector2 u = loop.current().u_applied;
  EXPECT_NEAR(u[kBow], max_move, 1e-15);
  EXPECT_NEAR(u[kStern], -max_move, 1e-15);
  EXPECT_EQ(loop.plant().applied_input(), u);
}

TEST(ClosedLoop, ANonFiniteOutsideCommandStopsTheLoopWithARow) {
  Scenario s = paper_pid();
  const RunModel model = build_run_model(s);
  ClosedLoop loop(model);
  loop.reset();
  EXPECT_TRUE(loop.step(Vector2(0.0, 0.0)));
  EXPECT_FALSE(loop.step(Vector2(std::nan(""), 0.0)));
  EXPECT_FALSE(loop.ok());
  EXPECT_NE(loop.status().find("non-finite"), std::string::npos) << loop.status();
  EXPECT_EQ(loop.rows().size(), 2u);
  EXPECT_FALSE(loop.step());  // stays stopped
}

// A controller outside the loop (step_from, hooks.command): the commands it
// returns are the run's, its exception stops the loop with a row and the
// built-in controller's kind of status.
TEST(ClosedLoop, StepFromACommandFunctionReproducesTheRunAndStopsOnItsException) {
  Scenario s = paper_pid();
  s.duration = 5;
  const RunModel model = build_run_model(s);
  const LoopResult reference = run_closed_loop(model);
  ASSERT_TRUE(reference.ok) << reference.status;
  LoopHooks hooks;
  hooks.command = [&](const ClosedLoop& loop) {
    return reference.rows[static_cast<size_t>(loop.sample_index())].u_cmd;
  };
  const LoopResult outside = run_closed_loop(model, hooks);
  ASSERT_TRUE(outside.ok) << outside.status;
  ASSERT_EQ(outside.rows.size(), reference.rows.size());
  for (size_t k = 0; k < outside.rows.size(); ++k) {
    EXPECT_EQ(outside.rows[k].x, reference.rows[k].x) << "k = " << k;
    EXPECT_EQ(outside.rows[k].status, SolveStatus::kExternal);
  }
  hooks.command = [](const ClosedLoop& loop) -> Vector2 {
    if (loop.sample_index() == 3) throw std::runtime_error("no command");
    return Vector2::Zero();
  };
  const LoopResult failed = run_closed_loop(model, hooks);
  EXPECT_FALSE(failed.ok);
  EXPECT_EQ(failed.status, "controller failed: no command at t = 0.3 s");
  EXPECT_EQ(failed.rows.size(), 4u);
}

}  // namespace
}  // namespace auvdive

namespace auvdive {
namespace {

// controller.disturbance.model chooses the offset-free PC-NMOL: the same
// scenario in a sea commands other elevator angles than the paper's
// PC-NMOL (and none is the paper's: the same commands as no key at all).
TEST(ClosedLoop, DisturbanceModelKeyChoosesTheOffsetFreeController) {
  auto commands = [](const std::vector<Override>& o) {
    const Scenario s = parse_scenario(
        "name: t\nduration: 20\nplant: {type: paper}\ncontroller: {type: pc-nmol}\n"
        "observer: {type: roso}\nwaves: {spectrum: pierson-moskowitz, load_scale: 0.3}\n",
        "test.yaml", o);
    const LoopResult r = run_closed_loop(build_run_model(s));
    EXPECT_TRUE(r.ok) << r.status;
    std::vector<double> u;
    for (const LogRow& row : r.rows) u.push_back(row.u_cmd[kBow]);
    return u;
  };
  const std::vector<double> plain = commands({});
  EXPECT_EQ(commands({parse_override("controller.disturbance.model=none")}), plain);
  const std::vector<double> wave = commands({parse_override("controller.disturbance.model=wave")});
  ASSERT_EQ(wave.size(), plain.size());
  EXPECT_NE(wave, plain);
}

}  // namespace
}  // namespace auvdive
