// Wave kinematics and Morison loads: the paper's sea (271 components) at
// 32 points. Goal: <= 5 us per evaluation of all points.
//
//   build-*/ocean_bench --benchmark_repetitions=10 --benchmark_report_aggregates_only
#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>
#include <random>
#include <vector>

#include "src/ocean/morison.h"
#include "src/ocean/wave_field.h"
#include "src/ocean/wave_probe.h"

namespace {

using namespace auvdive::ocean;

constexpr int kPoints = 32;

const WaveField& paper_sea() {
  static const WaveField f{SeaSpec{}};
  return f;
}

// 32 strips along a 5.94 m hull at 3.5 m depth, pitched 3 deg, 100 m along.
struct HullPoints {
  std::vector<double> x, y, d;
  HullPoints() {
    for (int j = 0; j < kPoints; ++j) {
      const double s = -2.97 + (j + 0.5) * 5.94 / kPoints;
      x.push_back(100.0 + s * std::cos(0.05));
      y.push_back(0.0);
      d.push_back(3.5 - s * std::sin(0.05));
    }
  }
};

// kinematics(t, out) of the kPoints points every 0.1 s; the items are
// point-component evaluations.
template <typename Kinematics>
void kinematics_loop(benchmark::State& state, Kinematics kinematics) {
  std::vector<PointKinematics> out(kPoints);
  double t = 0;
  for (auto _ : state) {
    kinematics(t, out.data());
    benchmark::DoNotOptimize(out.data());
    t += 0.1;
  }
  state.SetItemsProcessed(state.iterations() * kPoints * 271);
}

// Hull strips through kinematics(), which finds them equally spaced on a
// line and advances the phasors from strip to strip.
void BM_KinematicsHullStrips(benchmark::State& state) {
  const HullPoints h;
  kinematics_loop(state, [&](double t, PointKinematics* out) {
    paper_sea().kinematics(t, h.x.data(), h.y.data(), h.d.data(), kPoints, out);
  });
}
BENCHMARK(BM_KinematicsHullStrips);

// The same points given as a line.
void BM_KinematicsOnLine(benchmark::State& state) {
  const HullPoints h;
  const double sx = h.x[1] - h.x[0], sd = h.d[1] - h.d[0];
  kinematics_loop(state, [&](double t, PointKinematics* out) {
    paper_sea().kinematics_on_line(t, h.x[0], 0.0, h.d[0], sx, 0.0, sd, kPoints, out);
  });
}
BENCHMARK(BM_KinematicsOnLine);

// 32 scattered points: one complex exponential per component and point.
void BM_KinematicsScattered(benchmark::State& state) {
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> ux(-50, 50), ud(0, 10);
  std::vector<double> x(kPoints), y(kPoints), d(kPoints);
  for (int p = 0; p < kPoints; ++p) {
    x[p] = ux(rng);
    y[p] = ux(rng);
    d[p] = ud(rng);
  }
  kinematics_loop(state, [&](double t, PointKinematics* out) {
    paper_sea().kinematics(t, x.data(), y.data(), d.data(), kPoints, out);
  });
}
BENCHMARK(BM_KinematicsScattered);

// Fixed points on a vehicle at constant speed, stepped by the time
// recurrence (re-anchored every 1000 steps).
void BM_WaveProbeStep(benchmark::State& state) {
  const HullPoints h;
  auto f = std::make_shared<const WaveField>(SeaSpec{});
  WaveProbe probe(f, h.x, h.y, h.d, 1.832, 0.0, 0.0, 0.1);
  for (auto _ : state) {
    probe.step();
    benchmark::DoNotOptimize(probe.kinematics().data());
  }
  state.SetItemsProcessed(state.iterations() * kPoints * 271);
}
BENCHMARK(BM_WaveProbeStep);

// The paper plant's load: 16 strips, relative-velocity drag and inertia.
void BM_MorisonHullLoad16(benchmark::State& state) {
  const HullStrips s = make_hull_strips(5.94, 0.99, 16);
  HullMotion m;
  m.depth = 3.5;
  m.w = 0.05;
  m.pitch = 0.02;
  double t = 0;
  for (auto _ : state) {
    m.x = 1.832 * t;
    benchmark::DoNotOptimize(morison_hull_load(paper_sea(), s, {0.65, 1.95}, m, t));
    t += 0.1;
  }
}
BENCHMARK(BM_MorisonHullLoad16);

// The renderer's sea surface, 128 x 128 vertices.
void BM_ElevationGrid128(benchmark::State& state) {
  std::vector<float> grid(128 * 128);
  double t = 0;
  for (auto _ : state) {
    paper_sea().elevation_grid(t, -64, -64, 1.0, 1.0, 128, 128, grid.data());
    benchmark::DoNotOptimize(grid.data());
    t += 1.0 / 30;
  }
}
BENCHMARK(BM_ElevationGrid128)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
