// The C++ side of the Python module's step cost (bench/python_bench.py):
// one episode of the paper scenario (scenarios/paper_depth_keeping.yaml)
// stepped with ClosedLoop::step(u), the commands being those its built-in
// controller chose (recorded once), as auvdive.Env.step replays them. An
// iteration is reset + the 1000 steps of the 100 s duration.
#include <benchmark/benchmark.h>

#include <vector>

#include "src/sim/closed_loop.h"
#include "src/sim/run_model.h"

namespace auvdive {
namespace {

void BM_ClosedLoopEpisodePaper(benchmark::State& state) {
  const Scenario s =
      load_scenario(std::string(AUVDIVE_SOURCE_DIR) + "/scenarios/paper_depth_keeping.yaml");
  const RunModel model = build_run_model(s);
  std::vector<Vector2> commands;
  for (const LogRow& r : run_closed_loop(model).rows) commands.push_back(r.u_cmd);
  ClosedLoop loop(model);
  for (auto _ : state) {
    loop.reset();
    for (long k = 0; k < model.steps; ++k) loop.step(commands[static_cast<size_t>(k)]);
    benchmark::DoNotOptimize(loop.current().x.data());
  }
  state.counters["steps"] = static_cast<double>(model.steps);
  state.counters["per_step"] = benchmark::Counter(
      static_cast<double>(model.steps),
      benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_ClosedLoopEpisodePaper)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace auvdive
BENCHMARK_MAIN();
