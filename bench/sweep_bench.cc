// The per-run cost of a sweep, piece by piece: drawing and validating a
// run's scenario, building its parts (sea, MJCF, observer design,
// controller), and running the study's 100 s MuJoCo scenario.
#include <benchmark/benchmark.h>

#include "src/sim/closed_loop.h"
#include "src/sim/ocean_setup.h"
#include "src/sim/sweep.h"

namespace auvdive {
namespace {

const Sweep& study() {
  static const Sweep sw =
      load_sweep(std::string(AUVDIVE_SOURCE_DIR) + "/scenarios/mismatch_sweep.yaml",
                 {"parameters.controller.type={grid: [pc-nmol, pid]}"});
  return sw;
}

void BM_DrawAndValidateRun(benchmark::State& state) {
  long i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(make_sweep_run(study(), i));
    i = (i + 1) % study().total_runs();
  }
}
BENCHMARK(BM_DrawAndValidateRun)->Unit(benchmark::kMicrosecond);

void BM_WaveField(benchmark::State& state) {
  const Scenario s = make_sweep_run(study(), 0).scenario;
  for (auto _ : state) benchmark::DoNotOptimize(make_wave_field(s));
}
BENCHMARK(BM_WaveField)->Unit(benchmark::kMillisecond);

// The run's model (with its sea) and the loop's parts, as a sweep's
// preflight builds them.
void BM_BuildLoop(benchmark::State& state) {
  const Scenario s = make_sweep_run(study(), state.range(0)).scenario;
  for (auto _ : state) {
    const RunModel model = build_run_model(s);
    ClosedLoop loop(model);
    benchmark::DoNotOptimize(&loop);
  }
  state.SetLabel(choice_name("controller.type", s.controller.type));
}
BENCHMARK(BM_BuildLoop)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

// One whole 100 s run as the sweep does it (no files).
void BM_StudyRun(benchmark::State& state) {
  const SweepRun run = make_sweep_run(study(), state.range(0));
  RunOptions opt;
  opt.quiet = true;
  opt.figures = false;
  for (auto _ : state) benchmark::DoNotOptimize(execute_run(run.scenario, opt));
  state.SetLabel(choice_name("controller.type", run.scenario.controller.type));
}
BENCHMARK(BM_StudyRun)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace
}  // namespace auvdive

BENCHMARK_MAIN();
