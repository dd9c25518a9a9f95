// One PC-NMOL step (linearization, condensing, QP) timed over the states of
// a recorded closed-loop run on the paper plant (rest to 3.5 m, 60 s,
// Np = 30, Nu = 2, every bound of the paper), for both QP backends, and
// each backend alone on the QPs of that run; Hildreth with its polish (the
// default) and with the sweeps alone.
//
// Besides Google Benchmark's mean time per step, every step is timed on
// its own (steady_clock) and reported as counters: median_us and p99_us
// over all steps, qp_median_us and qp_p99_us over the steps that solved a
// QP, capped (share of QPs stopped at the iteration cap; in the step
// benchmark also those that fell back to the exact plan), qp_share, and
// allocs (heap allocations per step; glibc builds only).
//
//   build-*/mpc_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <vector>

#include "bench/paper_run.h"
#include "controllers/mpc/pc_nmol.h"
#include "src/plant/paper_model.h"
#include "src/plant/paper_plant.h"
#include "tests/mpc/allocation_counter.h"
#include "tests/mpc/owned_qp.h"

namespace auvdive {
namespace {

using bench::percentile;
using bench::recorded_run;
using bench::reference;
using bench::Sample;

using testing::heap_allocations;
using testing::OwnedQp;

PcNmolConfig paper_config(QpBackend backend, bool polish = true) {
  PcNmolConfig c;
  c.model = paper_model();
  c.qp_solver = backend;
  c.hildreth_polish = polish;
  return c;
}

void BM_PcNmolStep(benchmark::State& state, QpBackend backend, bool polish) {
  const std::vector<Sample>& run = recorded_run();
  PcNmolController controller(paper_config(backend, polish));
  std::vector<double> all_us, qp_us;
  all_us.reserve(1 << 20);
  qp_us.reserve(1 << 20);
  long qps = 0, capped = 0, steps = 0;
  size_t k = 0;
  // One pass untimed, so every buffer has its final size.
  for (const Sample& s : run) controller.step({s.t, s.x_hat, s.u_prev, &reference()});
  controller.reset();
  const long allocations_before = heap_allocations();
  for (auto _ : state) {
    const Sample& s = run[k];
    const auto t0 = std::chrono::steady_clock::now();
    const ControlOutput out = controller.step({s.t, s.x_hat, s.u_prev, &reference()});
    const auto t1 = std::chrono::steady_clock::now();
    benchmark::DoNotOptimize(out);
    const double us = std::chrono::duration<double, std::micro>(t1 - t0).count();
    if (all_us.size() < all_us.capacity()) all_us.push_back(us);
    if (controller.last_step_solved_qp()) {
      ++qps;
      if (out.status == SolveStatus::kApproximate || out.status == SolveStatus::kFallback) ++capped;
      if (qp_us.size() < qp_us.capacity()) qp_us.push_back(us);
    }
    ++steps;
    if (++k == run.size()) {
      // Start the run again from rest (outside the timing).
      state.PauseTiming();
      k = 0;
      controller.reset();
      state.ResumeTiming();
    }
  }
  const long allocated = heap_allocations() - allocations_before;
  state.counters["median_us"] = percentile(all_us, 0.5);
  state.counters["p99_us"] = percentile(all_us, 0.99);
  state.counters["qp_median_us"] = percentile(qp_us, 0.5);
  state.counters["qp_p99_us"] = percentile(qp_us, 0.99);
  state.counters["qp_share"] = steps ? static_cast<double>(qps) / steps : 0.0;
  state.counters["capped"] = qps ? static_cast<double>(capped) / qps : 0.0;
  state.counters["allocs"] = allocated >= 0 && steps ? static_cast<double>(allocated) / steps : -1;
}

// The QPs of the recorded run, as the controller built them.
const std::vector<OwnedQp>& captured_qps() {
  static const std::vector<OwnedQp> qps = [] {
    std::vector<OwnedQp> out;
    PcNmolController controller(paper_config(QpBackend::kActiveSet));
    for (const Sample& s : recorded_run()) {
      controller.step({s.t, s.x_hat, s.u_prev, &reference()});
      if (controller.last_step_solved_qp()) {
        const QpProblem p = controller.last_qp();
        out.push_back(OwnedQp::copy_of(p));
      }
    }
    return out;
  }();
  return qps;
}

// A backend alone (factorization and solve, cold start) on the run's QPs.
void BM_QpSolve(benchmark::State& state, QpBackend backend, bool polish) {
  const std::vector<OwnedQp>& qps = captured_qps();
  HildrethSettings hildreth;
  hildreth.polish = polish;
  auto solver = make_qp_solver(backend, hildreth);
  QpResult result;
  std::vector<double> us_list;
  us_list.reserve(1 << 20);
  long capped = 0, solves = 0;
  size_t k = 0;
  for (auto _ : state) {
    const OwnedQp& q = qps[k];
    const QpProblem p = q.view();
    const auto t0 = std::chrono::steady_clock::now();
    solver->solve(p, &result);
    const auto t1 = std::chrono::steady_clock::now();
    benchmark::DoNotOptimize(result.x.data());
    if (us_list.size() < us_list.capacity()) {
      us_list.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count());
    }
    capped += result.status == QpStatus::kApproximate;
    ++solves;
    if (++k == qps.size()) k = 0;
  }
  state.counters["median_us"] = percentile(us_list, 0.5);
  state.counters["p99_us"] = percentile(us_list, 0.99);
  state.counters["capped"] = solves ? static_cast<double>(capped) / solves : 0.0;
  state.counters["qps"] = static_cast<double>(qps.size());
}

// hildreth: with the polish (the default); hildreth_sweeps: the sweeps alone.
BENCHMARK_CAPTURE(BM_PcNmolStep, active_set, QpBackend::kActiveSet, true);
BENCHMARK_CAPTURE(BM_PcNmolStep, hildreth, QpBackend::kHildreth, true);
BENCHMARK_CAPTURE(BM_PcNmolStep, hildreth_sweeps, QpBackend::kHildreth, false);
BENCHMARK_CAPTURE(BM_QpSolve, active_set, QpBackend::kActiveSet, true);
BENCHMARK_CAPTURE(BM_QpSolve, hildreth, QpBackend::kHildreth, true);
BENCHMARK_CAPTURE(BM_QpSolve, hildreth_sweeps, QpBackend::kHildreth, false);

}  // namespace
}  // namespace auvdive

BENCHMARK_MAIN();
