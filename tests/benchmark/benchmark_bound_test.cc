// The benchmark's LQG bound: the analytic wave-load spectrum against the
// time-domain Morison load of one realization, and the bounds' ordering
// (unlimited <= deflection-limited <= rate- and deflection-limited).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <utility>

#include "src/sim/benchmark.h"
#include "src/sim/ocean_setup.h"
#include "src/sim/run.h"

namespace auvdive {
namespace {

Scenario sea_state_3(double heading_deg) {
  return parse_scenario(
      "waves: {spectrum: pierson-moskowitz, significant_height: 0.88, peak_period: 7.5, "
      "encounter_angle_deg: " +
          std::to_string(heading_deg) +
          ", seed: 3}\nreference: {depth: 3.5}\nsensors: {depth_noise_std: 0.01, "
          "pitch_noise_std_deg: 0.1}\n",
      "test");
}

// The spectra's variances against the load the paper plant is given along
// an hour of one realization (drag included: a few per cent).
TEST(WaveLoadSpectra, VarianceEqualsTheTimeDomainLoadOfARealization) {
  for (double heading : {0.0, 45.0, 135.0}) {
    const Scenario s = sea_state_3(heading);
    const LoadSpectra sp = wave_load_spectra(s, 3.5);
    double vz = 0, vm = 0;
    for (size_t i = 0; i < sp.omega.size(); ++i) {
      vz += sp.heave[i] * sp.d_omega;
      vm += sp.pitch[i] * sp.d_omega;
    }
    const WaveLoadFn load = paper_plant_wave_load(s, make_wave_field(s));
    double sz = 0, sm = 0;
    const int n = 36000;  // an hour at 0.1 s
    for (int k = 0; k < n; ++k) {
      const Vector2 f = load(0.1 * k, Vector4(0, 0, 3.5, 0));
      sz += f(0) * f(0);
      sm += f(1) * f(1);
    }
    EXPECT_NEAR(std::sqrt(sz / n), std::sqrt(vz), 0.05 * std::sqrt(vz)) << heading;
    EXPECT_NEAR(std::sqrt(sm / n), std::sqrt(vm), 0.05 * std::sqrt(vm)) << heading;
  }
}

// The benchmark's MuJoCo scenario (PID) in sea state 3 at `heading_deg`,
// `depth` and `duration` seconds, statistics after 40 s.
Scenario mujoco_sea_state_3(double heading_deg, double depth, double duration) {
  const auto num = [](double v) { return std::to_string(v); };
  return load_scenario(
      std::string(AUVDIVE_SOURCE_DIR) + "/scenarios/benchmark/base.yaml",
      {{"controller.type", "pid"},
       // base.yaml's models/dolphin_mk2.xml is found from the
       // repository's root; ctest runs in the build directory
       {"plant.model", std::string(AUVDIVE_SOURCE_DIR) + "/models/dolphin_mk2.xml"},
       {"waves.significant_height", "0.88"},
       {"waves.peak_period", "7.5"},
       {"waves.encounter_angle_deg", num(heading_deg)},
       {"waves.seed", "11"},
       {"seed", "11"},
       {"reference.depth", num(depth)},
       {"initial.depth", num(depth)},
       {"constraints.depth_min", "0"},
       {"constraints.depth_max", num(depth + 2)},
       {"duration", num(duration)},
       {"metrics.steady_start", "40"}});
}

// For the MuJoCo plant the spectra are the load of the MJCF's hull, not of
// the scenario's cylinder: their standard deviations against the settled
// wave_heave_force and wave_pitch_moment of a MuJoCo run (the plant's own
// sum over its strips, drag and buoyancy change included) in the same sea.
// Tolerance: three standard errors of a standard deviation estimated from
// the run's window, from the spectrum itself (a Gaussian process over T
// seconds: relative error of the variance sqrt(2 pi int S^2 dw / T) / var,
// half that for the standard deviation), plus 5 % for what the linear
// load leaves out (drag, the vehicle's own motion, the mast baring in a
// deep trough). The paper's cylinder, 1.5 times the load, fails it.
TEST(WaveLoadSpectra, MujocoHullMatchesTheLoadOfAMujocoRun) {
  const double duration = 1000, window = duration - 40;
  for (auto [heading, depth] :
       {std::pair{45.0, 3.5}, std::pair{135.0, 3.5}, std::pair{45.0, 6.0}}) {
    const Scenario s = mujoco_sea_state_3(heading, depth, duration);
    const LoadSpectra sp = wave_load_spectra(s, depth);
    double vz = 0, vm = 0, qz = 0, qm = 0;
    for (size_t i = 0; i < sp.omega.size(); ++i) {
      vz += sp.heave[i] * sp.d_omega;
      vm += sp.pitch[i] * sp.d_omega;
      qz += sp.heave[i] * sp.heave[i] * sp.d_omega;
      qm += sp.pitch[i] * sp.pitch[i] * sp.d_omega;
    }
    const double ez = 0.5 * std::sqrt(2 * M_PI * qz / window) / vz;
    const double em = 0.5 * std::sqrt(2 * M_PI * qm / window) / vm;
    RunOptions opt;
    opt.quiet = true;
    opt.figures = false;
    const RunOutcome run = execute_run(s, opt);
    ASSERT_TRUE(run.ok) << run.status;
    const double z = run.metrics.wave_heave_force_std_settled;
    const double m = run.metrics.wave_pitch_moment_std_settled;
    EXPECT_NEAR(z, std::sqrt(vz), (3 * ez + 0.05) * std::sqrt(vz)) << heading << " deg, " << depth;
    EXPECT_NEAR(m, std::sqrt(vm), (3 * em + 0.05) * std::sqrt(vm)) << heading << " deg, " << depth;
    // the paper plant's cylinder is not that hull
    Scenario paper = s;
    paper.plant.type = PlantType::kPaper;
    const LoadSpectra cyl = wave_load_spectra(paper, depth);
    double cz = 0;
    for (size_t i = 0; i < cyl.omega.size(); ++i) cz += cyl.heave[i] * cyl.d_omega;
    EXPECT_GT(std::sqrt(cz), (1 + 3 * ez + 0.05) * z) << heading << " deg, " << depth;
    std::printf(
        "%g deg %g m: heave %.1f N (spectrum %.1f, se %.3f), pitch %.1f N m (spectrum "
        "%.1f, se %.3f), cylinder heave %.1f N\n",
        heading, depth, z, std::sqrt(vz), ez, m, std::sqrt(vm), em, std::sqrt(cz));
  }
}

TEST(LqgDepthBound, OrderedByNoiseWavesAndDeflection) {
  const Scenario s = sea_state_3(45);
  const DepthBound b = lqg_depth_bound(s);
  EXPECT_GT(b.depth_rmse, 0);
  // the unlimited controller does at least as well as the deflection-limited one
  EXPECT_LE(b.depth_rmse, b.depth_rmse_deflection);
  EXPECT_GT(b.rho_deflection, b.rho);
  // a rougher sea or noisier sensors cannot help
  const DepthBound rough =
      lqg_depth_bound(with_overrides(s, {{"waves.significant_height", "1.9"}}, "test"));
  EXPECT_GT(rough.depth_rmse_deflection, b.depth_rmse_deflection);
  const DepthBound noisy =
      lqg_depth_bound(with_overrides(s, {{"sensors.depth_noise_std", "0.05"}}, "test"));
  EXPECT_GT(noisy.depth_rmse, b.depth_rmse);
  // in calm water only the sensor noise is left: far below the sea's bound
  const DepthBound calm = lqg_depth_bound(with_overrides(s, {{"waves.spectrum", "none"}}, "test"));
  EXPECT_LT(calm.depth_rmse, 0.1 * b.depth_rmse);
}

// Every constraint the rate-limited bound adds can only raise it: on the
// benchmark's three seas at the paper's heading the rate-limited bound is
// above the deflection-limited one, which is above the unlimited one; its
// dual search ends at the optimum (each rate cap met with equality, each
// deflection cap met or slack with its multiplier at the floor), where the dual
// value equals the depth variance of its controller.
TEST(LqgDepthBound, RateLimitedAboveDeflectionLimitedAboveUnlimited) {
  for (const char* hs : {"0.3", "0.88", "1.9"}) {
    const Scenario s = with_overrides(sea_state_3(45), {{"waves.significant_height", hs}}, "test");
    const DepthBound b = lqg_depth_bound(s);
    EXPECT_LE(b.depth_rmse, b.depth_rmse_deflection) << hs;
    EXPECT_LT(b.depth_rmse_deflection, b.depth_rmse_rate) << hs;
    const ConstrainedLqgSolution& r = b.rate_bound;
    ASSERT_TRUE(r.converged) << hs;
    EXPECT_LE(r.kkt_residual, 1e-6) << hs;
    const ActuatorLimits& lim = s.constraints.actuator;
    const double step = lim.rate_limit * s.controller.period();
    const double limit[] = {lim.bow_limit, lim.stern_limit};
    for (int i = 0; i < 2; ++i) {
      EXPECT_GT(r.lambda(i), 0) << hs;
      EXPECT_NEAR(r.lqg.step_variance(i), step * step, 1e-6 * step * step) << hs << " fin " << i;
      if (r.mu(i) > kMultiplierFloor) {
        EXPECT_NEAR(r.lqg.input_variance(i), limit[i] * limit[i], 1e-6 * limit[i] * limit[i]);
      } else {
        EXPECT_LE(r.lqg.input_variance(i), limit[i] * limit[i] * (1 + 1e-6)) << hs << " fin " << i;
      }
    }
    EXPECT_NEAR(r.bound_variance, r.lqg.output_variance, 1e-5 * r.lqg.output_variance) << hs;
    EXPECT_NEAR(b.depth_rmse_rate * b.depth_rmse_rate, r.bound_variance, 1e-12) << hs;
  }
}

}  // namespace
}  // namespace auvdive
