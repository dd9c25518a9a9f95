// The MuJoCo vehicle as a plant: trim, terminal heave velocity against the
// drag formula, the servos' slew limit, failures and bad models, and
// determinism across threads.
#include "src/physics/mujoco_plant.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <thread>
#include <vector>

namespace auvdive::physics {
namespace {

const std::string kModel = std::string(AUVDIVE_SOURCE_DIR) + "/models/dolphin_mk2.xml";

MujocoPlantConfig config(double speed = 1.832) {
  MujocoPlantConfig c;
  c.model_path = kModel;
  c.speed = speed;
  return c;
}

TEST(MujocoPlant, TrimmedVehicleAtRestHoldsItsDepth) {
  MujocoPlant plant(config(0.0));
  plant.reset(Vector4(0, 0, 3.5, 0));
  double max_drift = 0, max_pitch = 0;
  for (int k = 0; k < 600; ++k) {
    ASSERT_TRUE(plant.advance(Vector2::Zero(), 0.1)) << plant.failure();
    max_drift = std::max(max_drift, std::abs(plant.state()[kDepth] - 3.5));
    max_pitch = std::max(max_pitch, std::abs(plant.state()[kPitch]));
  }
  EXPECT_NEAR(plant.time(), 60.0, 1e-9);
  EXPECT_LT(max_drift, 0.01);
  EXPECT_LT(max_pitch, 0.002);
}

TEST(MujocoPlant, TrimmedVehicleAtSpeedHoldsItsDepth) {
  MujocoPlant plant(config());
  plant.reset(Vector4(0, 0, 3.5, 0));
  double max_drift = 0;
  for (int k = 0; k < 600; ++k) {
    ASSERT_TRUE(plant.advance(Vector2::Zero(), 0.1)) << plant.failure();
    max_drift = std::max(max_drift, std::abs(plant.state()[kDepth] - 3.5));
  }
  EXPECT_LT(max_drift, 0.02);
  EXPECT_NEAR(plant.pose().u, 1.832, 1e-3);  // the speed loop holds the surge speed
}

TEST(MujocoPlant, TerminalHeaveVelocityMatchesTheDragFormula) {
  // 2 % heavier than neutral, at rest, deep: it sinks at the velocity where
  // cross-flow drag of the strips and the broadside flat-plate drag of the
  // fins (CD = CD0 + 2 at 90 deg) balance the excess weight.
  MujocoPlantConfig c = config(0.0);
  c.perturb.mass = 1.02;
  MujocoPlant plant(c);
  plant.reset(Vector4(0, 0, 30.0, 0));
  for (int k = 0; k < 400; ++k) ASSERT_TRUE(plant.advance(Vector2::Zero(), 0.1));
  const VehicleParams& p = plant.params();
  double total_mass = 0;
  for (int b = 1; b < plant.model()->nbody; ++b) total_mass += plant.model()->body_mass[b];
  const double excess = total_mass * p.gravity - total_mass / 1.02 * p.gravity;
  double drag_area = 0;  // sum of Cd * reference area
  for (std::size_t i = 0; i < p.strip_x.size(); ++i) {
    drag_area += p.cross_flow_cd * p.strip_diameter[i] * p.strip_length[i];
  }
  for (const FinParams& f : p.fins) drag_area += (f.cd0 + 2.0) * f.area;
  const double w_terminal = std::sqrt(excess / (0.5 * p.water_density * drag_area));
  EXPECT_NEAR(plant.state()[kHeaveVel], w_terminal, 0.02 * w_terminal);
  // The drag's centre is not the centre of buoyancy (blunt nose, fine
  // tail), so it settles at a small pitch that the weak hydrostatic
  // stiffness (BG ~ 4 cm) allows; the cross-flow then drops by cos(pitch).
  EXPECT_LT(std::abs(plant.state()[kPitch]), 0.15);
}

TEST(MujocoPlant, ServosSlewAtTheRateLimitAndStopAtTheDeflectionLimit) {
  MujocoPlant plant(config());
  plant.reset(Vector4(0, 0, 3.5, 0));
  const double rate = 5.0 * M_PI / 180.0;
  Vector2 prev = plant.fins();
  double max_rate = 0;
  for (int k = 0; k < 20; ++k) {
    ASSERT_TRUE(plant.advance(Vector2(1.0, -1.0), 0.1));
    max_rate = std::max(max_rate, (plant.fins() - prev).cwiseAbs().maxCoeff() / 0.1);
    prev = plant.fins();
  }
  EXPECT_LT(max_rate, rate * 1.05);
  EXPECT_NEAR(plant.fins()[kBow], 2.0 * rate, 0.01);  // 2 s at 5 deg/s, lagging a little
  EXPECT_NEAR(plant.fins()[kStern], -2.0 * rate, 0.01);
  // Held long enough, the elevators stop at 30 and 25 degrees.
  for (int k = 0; k < 120; ++k) ASSERT_TRUE(plant.advance(Vector2(1.0, -1.0), 0.1));
  EXPECT_NEAR(plant.fins()[kBow], 30.0 * M_PI / 180.0, 2e-3);
  EXPECT_NEAR(plant.fins()[kStern], -25.0 * M_PI / 180.0, 2e-3);
}

TEST(MujocoPlant, NonFiniteCommandFailsCleanly) {
  MujocoPlant plant(config());
  plant.reset(Vector4(0, 0, 3.5, 0));
  EXPECT_FALSE(plant.advance(Vector2(std::nan(""), 0.0), 0.1));
  EXPECT_NE(plant.failure().find("not finite"), std::string::npos);
}

TEST(MujocoPlant, BlowUpIsReportedNotHidden) {
  // An absurd initial pitch rate makes the state explode; MuJoCo would
  // reset the data silently: the plant must say so.
  MujocoPlant plant(config());
  plant.reset(Vector4(0, 1e12, 3.5, 0));
  bool ok = true;
  for (int k = 0; k < 10 && ok; ++k) ok = plant.advance(Vector2::Zero(), 0.1);
  EXPECT_FALSE(ok);
  EXPECT_FALSE(plant.failure().empty());
}

std::string write_temp(const std::string& name, const std::string& text) {
  const auto path = std::filesystem::temp_directory_path() / name;
  std::ofstream(path) << text;
  return path.string();
}

TEST(MujocoPlant, BrokenMjcfGivesAClearError) {
  const std::string path = write_temp("auvdive_broken.xml", "<mujoco><worldbody><body>");
  MujocoPlantConfig c = config();
  c.model_path = path;
  try {
    MujocoPlant plant(c);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("could not load"), std::string::npos) << e.what();
  }
  c.model_path = "/nonexistent/vehicle.xml";
  EXPECT_THROW(MujocoPlant{c}, std::invalid_argument);
}

TEST(MujocoPlant, MissingNumericIsNamed) {
  std::ifstream in(kModel);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string key = "<numeric name=\"fin_lift_slope\"";
  const auto at = text.find(key);
  ASSERT_NE(at, std::string::npos);
  text.replace(at, key.size(), "<numeric name=\"fin_lift_slope_typo\"");
  // The copy keeps the mesh inline, so it loads from anywhere.
  const std::string path = write_temp("auvdive_missing_numeric.xml", text);
  MujocoPlantConfig c = config();
  c.model_path = path;
  try {
    MujocoPlant plant(c);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("fin_lift_slope"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
}

// A 20 s dive in waves, sampled every control period.
std::vector<double> dive(std::shared_ptr<const ocean::WaveField> waves,
                         MujocoIntegrator integrator = MujocoIntegrator::kEuler,
                         double timestep = 0.001) {
  MujocoPlantConfig c = config();
  c.waves = std::move(waves);
  c.step.integrator = integrator;
  c.step.timestep = timestep;
  MujocoPlant plant(c);
  plant.reset(Vector4(0, 0, 1.0, 0));
  std::vector<double> trace;
  for (int k = 0; k < 200; ++k) {
    const Vector2 u(0.3 * std::sin(0.05 * k), -0.2 * std::cos(0.07 * k));
    if (!plant.advance(u, 0.1)) break;
    for (int i = 0; i < 4; ++i) trace.push_back(plant.state()[i]);
    trace.push_back(plant.wave_load()[0]);
  }
  return trace;
}

TEST(MujocoPlant, TwoThreadsGiveTheSameTrajectoriesAsOneAfterTheOther) {
  ocean::SeaSpec a, b;
  a.seed = 11;
  b.seed = 12;
  b.heading = M_PI;
  auto wa = std::make_shared<const ocean::WaveField>(a);
  auto wb = std::make_shared<const ocean::WaveField>(b);
  const std::vector<double> serial_a = dive(wa), serial_b = dive(wb);
  ASSERT_EQ(serial_a.size(), 200u * 5u);
  std::vector<double> par_a, par_b;
  std::thread ta([&] { par_a = dive(wa); });
  std::thread tb([&] { par_b = dive(wb); });
  ta.join();
  tb.join();
  EXPECT_EQ(par_a, serial_a);  // bit for bit
  EXPECT_EQ(par_b, serial_b);
  EXPECT_NE(serial_a, serial_b);
  EXPECT_EQ(registered_passive_models(), 0);
}

// Two mjData of one mjModel, each with its own hydrodynamics (two seas):
// the dispatcher finds each simulation's loads by its mjData, so stepping
// them interleaved gives each the trajectory it has alone.
TEST(PassiveDispatch, SeveralDataOfOneModelEachGetTheirOwnHydrodynamics) {
  ModelPtr m = load_mjcf(kModel);
  const VehicleParams params = load_vehicle_params(m.get(), kModel);
  ocean::SeaSpec a, b;
  a.seed = 3;
  b.seed = 4;
  Hydrodynamics ha(params, std::make_shared<const ocean::WaveField>(a), 0.02);
  Hydrodynamics hb(params, std::make_shared<const ocean::WaveField>(b), 0.02);
  auto start = [&](mjData* d) {
    write_pose(params, pose_from_state(Vector4(0, 0, 2.0, 0), 1.8), d);
    mj_forward(m.get(), d);
  };
  auto run_alone = [&](Hydrodynamics* h) {
    DataPtr d(mj_makeData(m.get()));
    PassiveRegistration reg(d.get(), h);
    h->reset();
    start(d.get());
    for (int i = 0; i < 300; ++i) mj_step(m.get(), d.get());
    return std::vector<double>(d->qpos, d->qpos + m->nq);
  };
  const std::vector<double> alone_a = run_alone(&ha), alone_b = run_alone(&hb);
  ASSERT_NE(alone_a, alone_b);  // the two seas load the hull differently
  DataPtr da(mj_makeData(m.get())), db(mj_makeData(m.get()));
  PassiveRegistration ra(da.get(), &ha), rb(db.get(), &hb);
  EXPECT_EQ(registered_passive_models(), 2);
  ha.reset();
  hb.reset();
  start(da.get());
  start(db.get());
  for (int i = 0; i < 300; ++i) {
    mj_step(m.get(), da.get());
    mj_step(m.get(), db.get());
  }
  EXPECT_EQ(std::vector<double>(da->qpos, da->qpos + m->nq), alone_a);
  EXPECT_EQ(std::vector<double>(db->qpos, db->qpos + m->nq), alone_b);
}

// If something else in the process replaces mjcb_passive, the plant stops
// with a reason instead of running without its hydrodynamics.
TEST(PassiveDispatch, APlantStopsWhenTheDispatcherWasReplaced) {
  MujocoPlant plant(config());
  plant.reset(Vector4(0, 0, 2.0, 0));
  ASSERT_TRUE(plant.advance(Vector2::Zero(), 0.1));
  const mjfGeneric saved = mjcb_passive;
  mjcb_passive = nullptr;
  const bool ok = plant.advance(Vector2::Zero(), 0.1);
  mjcb_passive = saved;
  EXPECT_FALSE(ok);
  EXPECT_NE(plant.failure().find("mjcb_passive"), std::string::npos) << plant.failure();
}

// Euler is the default: MuJoCo 2.2's Euler already integrates joint
// damping implicitly, and the hydrodynamic forces come through the passive
// callback, which the implicit integrator does not differentiate, so both
// solve the same linear system each step (Euler at half the cost).
// MujocoStepSettings::wave_surge_force (scenario key plant.wave_surge_force)
// switches the axial wave inertia on: off, the load is computed (and
// logged in wave_surge_force) but not applied; on, it is the only change
// in the surge load, and the first step's surge acceleration changes by
// it over the surge mass (body masses plus the surge armature; level, so
// body x is world x).
TEST(MujocoPlant, WaveSurgeForceSettingAppliesTheAxialWaveInertia) {
  ocean::SeaSpec sea;
  auto waves = std::make_shared<const ocean::WaveField>(sea);
  auto make = [&](bool on) {
    MujocoPlantConfig c = config();
    c.waves = waves;
    c.step.wave_surge_force = on;
    return c;
  };
  EXPECT_FALSE(MujocoStepSettings{}.wave_surge_force);  // off by default
  MujocoPlant off(make(false)), on(make(true));
  // Find an instant with a sizeable axial wave load: step both in lock step.
  off.reset(Vector4(0, 0, 3.5, 0));
  on.reset(Vector4(0, 0, 3.5, 0));
  double u_off = 0, u_on = 0;
  for (int k = 0; k < 5000; ++k) {
    // The same state (and thruster trim) in both before each step.
    const SnamePose p = off.pose();
    const Vector2 f = off.fins();
    off.set_pose(p, f);
    on.set_pose(p, f);
    u_off = off.pose().u;
    u_on = on.pose().u;
    ASSERT_TRUE(off.step(Vector2::Zero()));
    ASSERT_TRUE(on.step(Vector2::Zero()));
    if (std::abs(on.hydrodynamics().last().axial_wave.X) > 50.0) break;
  }
  const HydroLoads& a = off.hydrodynamics().last();
  const HydroLoads& b = on.hydrodynamics().last();
  ASSERT_GT(std::abs(b.axial_wave.X), 50.0);
  EXPECT_DOUBLE_EQ(a.axial_wave.X, b.axial_wave.X);  // computed either way
  EXPECT_DOUBLE_EQ(a.wave_surge_force, b.wave_surge_force);
  EXPECT_NEAR(b.total.X - a.total.X, b.axial_wave.X, 1e-9 * std::abs(b.axial_wave.X));
  EXPECT_NEAR(b.total.M - a.total.M, b.axial_wave.M, 1e-9 + 1e-9 * std::abs(b.axial_wave.M));
  double mass = on.model()->dof_armature[on.params().dof_surge];
  for (int i = 1; i < on.model()->nbody; ++i) mass += on.model()->body_mass[i];
  const double dt = on.model()->opt.timestep;
  const double du = (on.pose().u - u_on) - (off.pose().u - u_off);
  EXPECT_NEAR(du, dt * b.axial_wave.X / mass, 0.05 * std::abs(dt * b.axial_wave.X / mass));
}

TEST(MujocoPlant, EulerAndImplicitIntegratorsAgree) {
  ocean::SeaSpec sea;
  sea.seed = 5;
  auto waves = std::make_shared<const ocean::WaveField>(sea);
  const std::vector<double> euler = dive(waves, MujocoIntegrator::kEuler);
  const std::vector<double> implicit = dive(waves, MujocoIntegrator::kImplicit);
  const std::vector<double> rk4 = dive(waves, MujocoIntegrator::kRk4);
  const std::vector<double> euler_fine = dive(waves, MujocoIntegrator::kEuler, 0.0005);
  ASSERT_EQ(euler.size(), implicit.size());
  auto max_state_diff = [](const std::vector<double>& a, const std::vector<double>& b) {
    double d = 0;
    for (size_t i = 0; i < a.size(); i += 5) {  // the four states, not the wave load
      for (size_t j = i; j < i + 4; ++j) d = std::max(d, std::abs(a[j] - b[j]));
    }
    return d;
  };
  EXPECT_LT(max_state_diff(euler, implicit), 1e-9);
  // Against RK4, Euler's difference is its truncation error: under a
  // centimetre over the 20 s dive at 1 ms, and at least first order
  // (halving the step removes at least 40 % of it; measured: 64 %).
  const double e1 = max_state_diff(euler, rk4), e2 = max_state_diff(euler_fine, rk4);
  EXPECT_LT(e1, 0.01);
  EXPECT_LT(e2, 0.6 * e1) << e1 << " " << e2;
}

}  // namespace
}  // namespace auvdive::physics
