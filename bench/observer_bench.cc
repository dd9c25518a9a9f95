// The cost of the observer designs (two CSDP solves each: the feasibility
// margin, then min gamma1) and of one observer sample (estimate + propagate)
// on the paper's model.
//
//   build-*/observer_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <cmath>

#include "controllers/observer/foso.h"
#include "controllers/observer/lmi.h"
#include "controllers/observer/roso.h"
#include "src/plant/paper_model.h"

namespace auvdive {
namespace {

void BM_DesignRoso(benchmark::State& state) {
  const DiveModel m = paper_model();
  for (auto _ : state) {
    RosoDesign d = design_roso(m);
    benchmark::DoNotOptimize(d.G);
  }
}
BENCHMARK(BM_DesignRoso)->Unit(benchmark::kMillisecond);

void BM_DesignFoso(benchmark::State& state) {
  const DiveModel m = paper_model();
  for (auto _ : state) {
    FosoDesign d = design_foso(m);
    benchmark::DoNotOptimize(d.L);
  }
}
BENCHMARK(BM_DesignFoso)->Unit(benchmark::kMillisecond);

// One sample of an observer running on the paper model's own trajectory.
template <typename MakeObserver>
void observer_sample(benchmark::State& state, MakeObserver make) {
  const DiveModel m = paper_model();
  auto obs = make(m);
  Vector4 x(0.02, 0.0, 2.0, 0.0);
  obs.reset(Vector4::Zero());
  long k = 0;
  for (auto _ : state) {
    const Vector2 u(0.1 * std::sin(0.05 * k), -0.1 * std::cos(0.03 * k));
    benchmark::DoNotOptimize(obs.estimate(m.output(x)));
    obs.propagate(u);
    x = m.step(x, u);
    ++k;
  }
}

void BM_RosoSample(benchmark::State& state) {
  observer_sample(state, [](const DiveModel& m) {
    return RosoObserver(m, Matrix4::Identity(), paper_roso_gain());
  });
}
BENCHMARK(BM_RosoSample);

void BM_FosoSample(benchmark::State& state) {
  observer_sample(state, [](const DiveModel& m) {
    Matrix42 L = Matrix42::Zero();
    L.bottomRows<2>() = Matrix2::Identity();
    return FosoObserver(m, L);
  });
}
BENCHMARK(BM_FosoSample);

}  // namespace
}  // namespace auvdive

BENCHMARK_MAIN();
