// One NPC step (nonlinear prediction with sensitivities, SLSQP) against one
// PC-NMOL step (linearization, condensing, one QP), on the same states: a
// closed-loop run recorded first on the paper plant (PC-NMOL with the
// active-set backend, rest to 3.5 m, 60 s, Np = 30, Nu = 2, every bound of
// the paper, calm water).
//
// BM_NpcVsPcNmol walks the recorded states in order and times, for each
// state, one step of each controller back to back (steady_clock), so both
// medians and their ratio come from the same run on the same machine
// load. Counters: npc_median_us, npc_p99_us, pcnmol_median_us,
// pcnmol_p99_us, ratio_median (npc / pcnmol), ratio_mean, and npc_evals
// (cost evaluations per NPC step). BM_NpcStep and BM_PcNmolStep time each
// controller alone (Google Benchmark's time per step).
//
//   build-*/npc_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <numeric>
#include <vector>

#include "bench/paper_run.h"
#include "controllers/mpc/npc.h"
#include "controllers/mpc/pc_nmol.h"
#include "src/plant/paper_model.h"
#include "src/plant/paper_plant.h"

namespace auvdive {
namespace {

using bench::active_set_config;
using bench::percentile;
using bench::recorded_run;
using bench::reference;
using bench::Sample;

NpcConfig npc_config() {
  NpcConfig c;
  c.model = paper_model();
  return c;
}

template <typename F>
double time_us(F&& f) {
  const auto t0 = std::chrono::steady_clock::now();
  f();
  const auto t1 = std::chrono::steady_clock::now();
  return std::chrono::duration<double, std::micro>(t1 - t0).count();
}

void BM_NpcVsPcNmol(benchmark::State& state) {
  const std::vector<Sample>& run = recorded_run();
  NpcController npc(npc_config());
  PcNmolController pc(active_set_config());
  std::vector<double> npc_us, pc_us;
  long evals = 0, npc_steps = 0;
  size_t k = 0;
  for (auto _ : state) {
    const Sample& s = run[k];
    const ControlInput in{s.t, s.x_hat, s.u_prev, &reference()};
    ControlOutput a, b;
    pc_us.push_back(time_us([&] { b = pc.step(in); }));
    npc_us.push_back(time_us([&] { a = npc.step(in); }));
    benchmark::DoNotOptimize(a);
    benchmark::DoNotOptimize(b);
    evals += a.iterations;
    ++npc_steps;
    if (++k == run.size()) {
      k = 0;
      npc.reset();
      pc.reset();
    }
  }
  const double npc_med = percentile(npc_us, 0.5), pc_med = percentile(pc_us, 0.5);
  const double npc_mean = std::accumulate(npc_us.begin(), npc_us.end(), 0.0) / npc_us.size();
  const double pc_mean = std::accumulate(pc_us.begin(), pc_us.end(), 0.0) / pc_us.size();
  state.counters["npc_median_us"] = npc_med;
  state.counters["npc_p99_us"] = percentile(npc_us, 0.99);
  state.counters["pcnmol_median_us"] = pc_med;
  state.counters["pcnmol_p99_us"] = percentile(pc_us, 0.99);
  state.counters["ratio_median"] = pc_med > 0 ? npc_med / pc_med : 0.0;
  state.counters["ratio_mean"] = pc_mean > 0 ? npc_mean / pc_mean : 0.0;
  state.counters["npc_evals"] = npc_steps ? static_cast<double>(evals) / npc_steps : 0.0;
}
BENCHMARK(BM_NpcVsPcNmol)->Iterations(3 * 601);

template <typename C>
void step_alone(benchmark::State& state, C* controller) {
  const std::vector<Sample>& run = recorded_run();
  size_t k = 0;
  for (auto _ : state) {
    const Sample& s = run[k];
    benchmark::DoNotOptimize(controller->step({s.t, s.x_hat, s.u_prev, &reference()}));
    if (++k == run.size()) {
      k = 0;
      controller->reset();
    }
  }
}

void BM_NpcStep(benchmark::State& state) {
  NpcController npc(npc_config());
  step_alone(state, &npc);
}
BENCHMARK(BM_NpcStep)->Unit(benchmark::kMicrosecond);

void BM_PcNmolStep(benchmark::State& state) {
  PcNmolController pc(active_set_config());
  step_alone(state, &pc);
}
BENCHMARK(BM_PcNmolStep)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace auvdive

BENCHMARK_MAIN();
