// The depth-keeping benchmark: every controller against the same seas on
// the MuJoCo vehicle, a leaderboard, and the LQG reference bound beside it.
//
// The suite (benchmark_suite) is fixed and versioned (kBenchmarkVersion):
// sea states 2, 3 and 4 of the North Pacific table (Pierson-Moskowitz,
// significant height 0.3, 0.88, 1.9 m, modal peak period 7.5, 7.5, 8.8 s),
// headings 0, 45, 90, 135 and 180 deg (0 = following sea), depths 3.5 m
// (bounds 0-5 m) and 6 m (bounds 0-8 m), 5 seeds, 200 s runs that start at
// the reference depth, statistics after 20 s. It is run as sweeps
// (sweep.h): one per controller, sea state and depth, each a grid over the
// headings with the seeds as its draws, into OUT/runs/<controller>/<ss>_d<depth>/,
// so threads, resuming and shards are the sweep's. All sweeps share the
// sweep seed: draw d meets the same wave and sensor seeds in every sweep
// (common random numbers across controllers, sea states and depths).
//
// A controller is a name and the scenario overrides that make it
// (benchmark_controllers): the built-in names pid, pc-nmol and npc, or an
// entry NAME=KEY=VALUE;KEY=VALUE... of the --controllers list, which
// enters any controller the scenario keys can describe (a plugin:
// mine=controller.type=plugin;controller.plugin.path=libmine.so).
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "controllers/dive_model/lqg_bound.h"
#include "src/sim/scenario.h"
#include "src/sim/sweep.h"

namespace auvdive {

inline constexpr const char* kBenchmarkVersion = "auvdive-depth-benchmark-1";

struct BenchmarkSeaState {
  std::string name;  // "ss3"
  int number = 3;
  double significant_height = 0.88;  // [m]
  double peak_period = 7.5;          // [s], modal
};

struct BenchmarkDepth {
  double depth = 3.5;  // reference and initial depth [m]
  double depth_min = 0;
  double depth_max = 5;  // constraints.depth_min/max of its runs [m]
};

struct BenchmarkSuite {
  std::string version = kBenchmarkVersion;
  bool quick = false;
  std::vector<BenchmarkSeaState> sea_states;
  std::vector<double> headings_deg;
  std::vector<BenchmarkDepth> depths;
  long seeds = 5;
  double duration = 200;     // [s]
  double steady_start = 20;  // start of the statistics window [s]
  std::uint64_t seed = 2017;
};

// The full suite, or the --quick subset (sea states 2 and 3, headings 45
// and 135 deg, 3.5 m, 2 seeds, 30 s runs, statistics after 10 s).
BenchmarkSuite benchmark_suite(bool quick);

struct BenchmarkController {
  std::string name;
  std::vector<Override> overrides;
};

// The built-in controllers: pid, pc-nmol, npc (with npc.max_time 0, so
// that its results do not depend on the machine's load).
const std::vector<BenchmarkController>& builtin_benchmark_controllers();

// Parses a --controllers list (comma-separated; "" gives pid, pc-nmol,
// npc). Throws ScenarioError naming the entry: an unknown name (listing
// the known ones), a name that is not [a-z0-9_-]+, a name twice, an
// override without '='.
std::vector<BenchmarkController> benchmark_controllers(const std::string& list);

// The scenario keys the suite sets for each condition, which --set may not
// change.
const std::vector<std::string>& benchmark_condition_keys();

// The sweep of one controller at one sea state and depth: base is the
// benchmark's base scenario file, sets the user's --set KEY=VALUE (every
// run). Throws ScenarioError.
Sweep benchmark_sweep(const BenchmarkSuite& suite, const BenchmarkController& c,
                      const BenchmarkSeaState& sea, const BenchmarkDepth& depth,
                      const std::string& base, const std::vector<std::string>& sets);

// ---- the LQG reference bound -------------------------------------------------

// The one-sided spectra of the wave heave force [N^2 s/rad] and pitch
// moment [(N m)^2 s/rad] over the encounter frequency (bins of d_omega
// from 0) on the hull the scenario's plant flies, running level at
// vehicle.speed with its reference point at `depth` through the scenario's
// sea: the Morison inertia load of each wave frequency (rho Cm A times the
// fluid's vertical acceleration at the strip's axis, summed over the strips
// with their phase along the hull), its variance S(omega) d_omega put in
// the bin of |omega - k U cos(heading)|. The hull: for plant.type paper
// the waves.strips strips of a vehicle.length x vehicle.diameter cylinder
// with waves.inertia_coefficient (hull_strips_from, the load the paper
// plant gets); for plant.type mujoco the MJCF's strips (station, diameter,
// length, axis depth, hull_inertia_cm, water density, after the
// scenario's perturb.*), the strip part of the plant's wave_heave_force and
// wave_pitch_moment. Left out: the drag term (quadratic, a few per cent of
// the load); for MuJoCo also the change of buoyancy under the wave, zero to
// first order while hull and mast are submerged (a clipping nonlinearity
// when a trough bares the mast top, 0.5 m under the still surface at
// 3.5 m). Throws ScenarioError if plant.model cannot be read.
struct LoadSpectra {
  std::vector<double> omega;
  std::vector<double> heave;
  std::vector<double> pitch;
  double d_omega = 0.01;
};
LoadSpectra wave_load_spectra(const Scenario& s, double depth);

struct DepthBound {
  double depth_rmse = 0;  // [m]
  double input_rms = 0;   // sqrt(E u'u) [rad]
  double rho = 0;         // the input weight at which the depth variance converged
  // The same with E u'u held to bow_limit^2 + stern_limit^2 (rho raised
  // until the LQG input's mean square is that): no controller whose
  // deflections stay within the limits does better on the linear plant
  // (its E u'u is at most that; the LQG of weight rho minimizes
  // E z^2 + rho E u'u over all causal controllers).
  double depth_rmse_deflection = 0;
  double rho_deflection = 0;
  // The same with the rate limit too (solve_rate_limited_lqg, the input
  // as a state): per elevator E u_i^2 <= limit_i^2 and E du_i^2 <=
  // (rate_limit Ts)^2, which every controller within the hard limits meets;
  // the square root of the dual value, a lower bound for all of them on the
  // linear plant at any multipliers (rate_bound.converged: at the optimum).
  double depth_rmse_rate = 0;
  ConstrainedLqgSolution rate_bound;
  ShapingFilter heave, pitch;
  double heave_force_std = 0, pitch_moment_std = 0;  // of the spectra [N], [N m]
};

// The depth RMSE of the LQG controller of the paper's linear model
// (paper_model() without g, at controller.period) whose wave load is the
// two shaping filters fitted to wave_load_spectra at reference depth
// (independent channels; the physical mapping: force over
// vehicle.heave_mass, moment over vehicle.pitch_inertia, times
// waves.load_scale), measured with the scenario's sensor noise (at least
// 1e-6 m and rad). The input weight rho falls by decades from 1e-2 until
// the depth variance changes by less than 0.1 % (or 1e-12); the limited
// bounds take the limits of constraints.actuator. Throws
// std::runtime_error if a Riccati equation has no solution.
DepthBound lqg_depth_bound(const Scenario& s);

// ---- running ---------------------------------------------------------------------

struct BenchmarkOptions {
  std::string out_dir;
  std::string base;  // the base scenario file
  std::vector<BenchmarkController> controllers;
  std::vector<std::string> sets;
  bool quick = false;
  int jobs = 1;
  int shard_index = 1, shard_count = 1;
  bool quiet = false;
};

struct BenchmarkOutcome {
  long executed = 0, resumed = 0, errors = 0;
  bool interrupted = false;
  bool complete = false;  // every run of the suite is in the directory
  std::string figure_error;
  nlohmann::ordered_json leaderboard;  // empty unless complete
  double wall_time_s = 0;
};

// Runs (or resumes) every sweep of the suite into opt.out_dir/runs/, then,
// when the directory holds every run (not with --shard), writes
// leaderboard.json, leaderboard.md and figures/. Throws ScenarioError for
// bad input (checked before any run starts).
BenchmarkOutcome run_benchmark(const BenchmarkOptions& opt);

// The leaderboard of the records of the suite's sweeps: every field but
// "timing" reproducible. timing may be null.
nlohmann::ordered_json benchmark_leaderboard(
    const BenchmarkSuite& suite, const std::vector<BenchmarkController>& controllers,
    const std::vector<std::vector<std::vector<Sweep>>>& sweeps,
    const std::vector<std::vector<std::vector<SweepRecords>>>& records,
    const nlohmann::ordered_json& timing);

// leaderboard.md from the leaderboard (the timing table last, after the
// line "## Timing").
std::string leaderboard_markdown(const nlohmann::ordered_json& board);

}  // namespace auvdive
