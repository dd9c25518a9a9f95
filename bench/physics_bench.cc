// The MuJoCo vehicle's step with and without the hydrodynamics, where the
// time goes (wave sampling, loads), and 100 s of the sea-state-3 dive at
// 1 kHz physics as a real-time factor, for the vertical-plane model and
// the 6-DOF model (models/dolphin_mk2_6dof.xml, the *6dof benchmarks).
//
//   build-*/physics_bench [--benchmark_filter=...]
#include <benchmark/benchmark.h>

#include <chrono>
#include <cstdlib>
#include <memory>

#include "src/physics/mujoco_plant.h"
#include "src/physics/mujoco_plant_6dof.h"

namespace auvdive::physics {
namespace {

const std::string kModel = std::string(AUVDIVE_SOURCE_DIR) + "/models/dolphin_mk2.xml";
const std::string kModel6dof = std::string(AUVDIVE_SOURCE_DIR) + "/models/dolphin_mk2_6dof.xml";

std::shared_ptr<const ocean::WaveField> sea_state_3() {
  static const auto waves = std::make_shared<const ocean::WaveField>(ocean::SeaSpec{});
  return waves;
}

// The integrator of every benchmark (plant.integrator): AUVDIVE_INTEGRATOR
// in the environment, default euler (the scenario's default).
MujocoIntegrator integrator() {
  const std::string e = std::getenv("AUVDIVE_INTEGRATOR") ? std::getenv("AUVDIVE_INTEGRATOR") : "";
  return e == "rk4"        ? MujocoIntegrator::kRk4
         : e == "implicit" ? MujocoIntegrator::kImplicit
                           : MujocoIntegrator::kEuler;
}

MujocoPlantConfig config(bool hydro, std::shared_ptr<const ocean::WaveField> waves,
                         double wave_period = 0.02) {
  MujocoPlantConfig c;
  c.step.integrator = integrator();
  c.model_path = kModel;
  c.hydrodynamics = hydro;
  c.waves = std::move(waves);
  c.step.wave_update_period = wave_period;
  return c;
}

// One plant step (servo slew, speed loop, mj_step, health check).
void run_steps(benchmark::State& state, const MujocoPlantConfig& c) {
  MujocoPlant plant(c);
  plant.reset(Vector4(0, 0, 3.5, 0));
  long k = 0;
  for (auto _ : state) {
    if (!c.hydrodynamics && k % 20000 == 0) {
      // Without buoyancy it falls: start again now and then.
      state.PauseTiming();
      plant.reset(Vector4(0, 0, 3.5, 0));
      state.ResumeTiming();
    }
    if (!plant.step(Vector2(0.1 * ((k >> 10) & 1), -0.05))) {
      state.SkipWithError(plant.failure().c_str());
      break;
    }
    ++k;
  }
  state.counters["sim_s_per_wall_s"] = benchmark::Counter(
      static_cast<double>(k) * plant.model()->opt.timestep, benchmark::Counter::kIsRate);
}

void BM_MujocoStepBare(benchmark::State& state) {
  // mj_step of the model alone, no callback work.
  ModelPtr m = load_mjcf(kModel);
  const MujocoIntegrator i = integrator();
  m->opt.integrator = i == MujocoIntegrator::kRk4        ? mjINT_RK4
                      : i == MujocoIntegrator::kImplicit ? mjINT_IMPLICIT
                                                         : mjINT_EULER;
  DataPtr d(mj_makeData(m.get()));
  for (auto _ : state) mj_step(m.get(), d.get());
}
BENCHMARK(BM_MujocoStepBare);

void BM_PlantStepNoHydro(benchmark::State& state) {
  run_steps(state, config(false, nullptr));
}
BENCHMARK(BM_PlantStepNoHydro);

void BM_PlantStepCalm(benchmark::State& state) {
  run_steps(state, config(true, ocean::WaveField::calm()));
}
BENCHMARK(BM_PlantStepCalm);

void BM_PlantStepSeaState3(benchmark::State& state) {
  run_steps(state, config(true, sea_state_3(), 0.02));
}
BENCHMARK(BM_PlantStepSeaState3);

void BM_PlantStepSeaState3ExactWaves(benchmark::State& state) {
  run_steps(state, config(true, sea_state_3(), 0.0));
}
BENCHMARK(BM_PlantStepSeaState3ExactWaves);

// One wave sample at all the vehicle's points (hull strips, fins, mast):
// what a wave update costs, every plant.wave_update_period.
void BM_WaveSample(benchmark::State& state) {
  ModelPtr m = load_mjcf(kModel);
  Hydrodynamics hydro(load_vehicle_params(m.get(), kModel), sea_state_3(), 0.0);
  SnamePose pose;
  pose.depth = 3.5;
  pose.u = 1.832;
  double t = 0;
  for (auto _ : state) {
    pose.x = 1.832 * t;
    benchmark::DoNotOptimize(hydro.exact_kinematics(t, pose));
    t += 0.02;
  }
}
BENCHMARK(BM_WaveSample);

// The loads alone from interpolated kinematics (no MuJoCo).
void BM_HydroLoadsInterpolated(benchmark::State& state) {
  ModelPtr m = load_mjcf(kModel);
  Hydrodynamics hydro(load_vehicle_params(m.get(), kModel), sea_state_3(), 0.02);
  SnamePose pose;
  pose.depth = 3.5;
  pose.u = 1.832;
  const double fins[2] = {0.1, -0.05};
  double t = 0;
  for (auto _ : state) {
    pose.x = 1.832 * t;
    benchmark::DoNotOptimize(hydro.loads(t, pose, fins));
    t += 0.001;
  }
}
BENCHMARK(BM_HydroLoadsInterpolated);

// 100 s of physics at 1 kHz in the paper's sea, elevators moving at 10 Hz:
// the plant's share of the main scenario, as a real-time factor.
void BM_Dive100sSeaState3(benchmark::State& state) {
  double factor = 0;
  for (auto _ : state) {
    MujocoPlant plant(config(true, sea_state_3(), 0.02));
    plant.reset(Vector4(0, 0, 0.0, 0));
    const auto start = std::chrono::steady_clock::now();
    for (int k = 0; k < 1000; ++k) {
      const Vector2 u(k < 300 ? 0.3 : 0.0, k < 300 ? -0.1 : 0.05);
      if (!plant.advance(u, 0.1)) {
        state.SkipWithError(plant.failure().c_str());
        return;
      }
    }
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    factor = 100.0 / wall;
  }
  state.counters["realtime_factor"] = factor;
}
BENCHMARK(BM_Dive100sSeaState3)->Unit(benchmark::kMillisecond)->Iterations(3);

// One 6-DOF plant step in the paper's sea (45 deg), heading hold off.
void BM_PlantStepSeaState3_6dof(benchmark::State& state) {
  MujocoPlantConfig c = config(true, sea_state_3(), 0.02);
  c.model_path = kModel6dof;
  MujocoPlant6dof plant(c);
  plant.reset(Vector4(0, 0, 3.5, 0));
  long k = 0;
  for (auto _ : state) {
    if (!plant.step(Vector2(0.1 * ((k >> 10) & 1), -0.05))) {
      state.SkipWithError(plant.failure().c_str());
      break;
    }
    ++k;
  }
  state.counters["sim_s_per_wall_s"] = benchmark::Counter(
      static_cast<double>(k) * plant.model()->opt.timestep, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_PlantStepSeaState3_6dof);

// The 6-DOF model's 100 s dive in the paper's sea with the heading hold on
// (the same elevator schedule as BM_Dive100sSeaState3).
void BM_Dive100sSeaState3_6dof(benchmark::State& state) {
  double factor = 0;
  for (auto _ : state) {
    MujocoPlantConfig c = config(true, sea_state_3(), 0.02);
    c.model_path = kModel6dof;
    MujocoPlant6dof plant(c);
    plant.reset(Vector4(0, 0, 0.0, 0));
    const auto start = std::chrono::steady_clock::now();
    for (int k = 0; k < 1000; ++k) {
      const Vector2 u(k < 300 ? 0.3 : 0.0, k < 300 ? -0.1 : 0.05);
      if (!plant.advance(u, 0.1)) {
        state.SkipWithError(plant.failure().c_str());
        return;
      }
    }
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    factor = 100.0 / wall;
  }
  state.counters["realtime_factor"] = factor;
}
BENCHMARK(BM_Dive100sSeaState3_6dof)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace
}  // namespace auvdive::physics

BENCHMARK_MAIN();
