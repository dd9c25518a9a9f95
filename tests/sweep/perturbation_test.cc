// A perturbation drawn by a sweep reaches the MuJoCo plant: 10 % more mass
// sinks the vehicle, 10 % more buoyancy lifts it, by the amount Newton's
// second law gives for the extra weight on the heave mass.
#include <gtest/gtest.h>

#include <cmath>

#include "src/physics/mujoco_plant.h"
#include "src/sim/run.h"
#include "src/sim/run_model.h"
#include "src/sim/sweep.h"

namespace auvdive {
namespace {

// Short calm-water runs at the reference depth, one per grid point.
const std::string kSweep = std::string(R"(
name: mass_step
base:
  duration: 1.0
  plant: {type: mujoco, model: )") +
                           AUVDIVE_SOURCE_DIR + R"(/models/dolphin_mk2.xml}
  controller: {type: pid}
  observer: {type: truth}
  reference: {depth: 3.5}
  initial: {depth: 3.5}
runs: 1
parameters:
  perturb.mass: {grid: [1.0, 1.1, 1.0]}
  perturb.buoyancy: {grid: [1.0, 1.1]}
)";

struct Outcome {
  std::vector<double> t, depth;
};

Outcome run_point(const Sweep& sw, long index, Scenario* scenario = nullptr) {
  const SweepRun run = make_sweep_run(sw, index);
  if (scenario) *scenario = run.scenario;
  RunOptions opt;
  opt.quiet = true;
  const RunOutcome r = execute_run(run.scenario, opt);
  EXPECT_TRUE(r.ok) << r.status;
  Outcome o;
  for (const LogRow& row : r.loop.rows) {
    o.t.push_back(row.t);
    o.depth.push_back(row.x[kDepth]);
  }
  return o;
}

TEST(Perturbation, MoreMassSinksAndMoreBuoyancyLiftsByNewtonsLaw) {
  const Sweep sw = parse_sweep(kSweep, "perturbation_test");
  ASSERT_EQ(sw.total_runs(), 6);
  // points: (mass, buoyancy) = (1,1) (1,1.1) (1.1,1) (1.1,1.1) (1,1) (1,1.1)
  Scenario base_s, heavy_s;
  const Outcome base = run_point(sw, 0, &base_s);
  const Outcome heavy = run_point(sw, 2, &heavy_s);
  const Outcome buoyant = run_point(sw, 1);
  ASSERT_EQ(heavy_s.perturb.mass, 1.1);
  ASSERT_EQ(heavy_s.perturb.buoyancy, 1.0);

  // the extra weight and the heave mass it accelerates, from the models as
  // the plant loads them (body masses, heave armature = added mass)
  auto heave_numbers = [](const Scenario& s, double* mass, double* added) {
    const physics::MujocoPlant plant(build_run_model(s).mujoco_plant);
    const physics::MujocoPlant* mj = &plant;
    *mass = 0;
    for (int b = 1; b < mj->model()->nbody; ++b) *mass += mj->model()->body_mass[b];
    *added = mj->params().added_mass_heave;
  };
  double m0 = 0, a0 = 0, m1 = 0, a1 = 0;
  heave_numbers(base_s, &m0, &a0);
  heave_numbers(heavy_s, &m1, &a1);
  EXPECT_NEAR(m1 / m0, 1.1, 1e-12);
  EXPECT_NEAR(a1, a0, 1e-9);  // the added mass is the water's, not scaled with the mass

  // starting from the same state, the difference in depth grows as
  // a t^2 / 2 with a = dW / (m + a_heave), less what drag and the
  // controller's reaction take away (both oppose the motion): between 70 %
  // and 100 % of it after 0.5 s
  const double accel = (m1 - m0) * 9.81 / (m1 + a1);
  const size_t k = 5;  // t = 0.5 s at Ts = 0.1 s
  ASSERT_NEAR(base.t[k], 0.5, 1e-12);
  const double expected = 0.5 * accel * 0.25;
  const double sink = heavy.depth[k] - base.depth[k];
  EXPECT_GT(sink, 0.7 * expected) << "expected about " << expected << " m deeper";
  EXPECT_LT(sink, 1.02 * expected);
  // and it keeps sinking relative to the base: deeper at every sample after t = 0
  for (size_t i = 1; i < base.t.size(); ++i) EXPECT_GT(heavy.depth[i], base.depth[i]) << i;

  // 10 % more buoyancy: the vehicle rises relative to the base
  for (size_t i = 1; i < base.t.size(); ++i) EXPECT_LT(buoyant.depth[i], base.depth[i]) << i;

  // the third grid value repeats the first: the same run, bit for bit
  const Outcome again = run_point(sw, 4);
  EXPECT_EQ(again.depth, base.depth);
}

}  // namespace
}  // namespace auvdive
