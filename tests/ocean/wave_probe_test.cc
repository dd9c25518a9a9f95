// The phasor recurrence in time against direct evaluation, over an hour.
#include "src/ocean/wave_probe.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <stdexcept>

namespace auvdive::ocean {
namespace {

// Sixteen strips of a hull running at 1.832 m/s, 3.5 m deep, pitched.
struct Hull {
  std::vector<double> x, y, d;
  Hull() {
    for (int j = 0; j < 16; ++j) {
      const double s = -2.97 + (j + 0.5) * 5.94 / 16;
      x.push_back(s * std::cos(0.05));
      y.push_back(0.0);
      d.push_back(3.5 - s * std::sin(0.05));
    }
  }
};

// The largest error of the probe over an hour at 0.1 s steps, relative to
// the std of each quantity.
void expect_drift_below(int reanchor_steps, double tol) {
  SeaSpec spec;
  const auto f = std::make_shared<const WaveField>(spec);
  const Hull h;
  const double U = 1.832, dt = 0.1;
  WaveProbe probe(f, h.x, h.y, h.d, U, 0.0, 0.0, dt, reanchor_steps);
  const double eta_std = std::sqrt(f->spectral_moment(0));
  const double w_std = std::sqrt(f->spectral_moment(2));
  const double dw_std = std::sqrt(f->spectral_moment(4));
  double worst = 0;
  std::vector<double> xe(16);
  std::vector<PointKinematics> direct(16);
  for (int step = 0; step <= 36000; ++step) {
    // compare every 97 steps (and at the end) to keep the test quick
    if (step % 97 == 0 || step == 36000) {
      const double t = probe.time();
      ASSERT_NEAR(t, step * dt, 1e-9);
      for (int p = 0; p < 16; ++p) xe[p] = h.x[p] + U * t;
      f->kinematics(t, xe.data(), h.y.data(), h.d.data(), 16, direct.data());
      for (int p = 0; p < 16; ++p) {
        const PointKinematics& a = probe.kinematics()[p];
        worst = std::max(worst, std::abs(a.eta - direct[p].eta) / eta_std);
        worst = std::max(worst, std::abs(a.w - direct[p].w) / w_std);
        worst = std::max(worst, std::abs(a.u - direct[p].u) / w_std);
        worst = std::max(worst, std::abs(a.dw - direct[p].dw) / dw_std);
        worst = std::max(worst, std::abs(a.du - direct[p].du) / dw_std);
      }
    }
    if (step < 36000) probe.step();
  }
  EXPECT_LT(worst, tol) << "reanchor every " << reanchor_steps;
  ::testing::Test::RecordProperty("worst_relative_error_" + std::to_string(reanchor_steps),
                                  std::to_string(worst));
  std::printf("reanchor %d: worst error over an hour %.3g of the std\n", reanchor_steps, worst);
}

// Without re-anchoring the rounding of 36000 rotations stays below 1e-9 of
// the signal (each rotation is off by an ulp in angle and magnitude).
TEST(WaveProbeTest, DriftOverAnHourWithoutReanchoring) {
  expect_drift_below(0, 1e-9);
}

TEST(WaveProbeTest, DriftOverAnHourReanchoredEveryMinute) {
  expect_drift_below(600, 1e-10);
}

TEST(WaveProbeTest, RejectsBadArguments) {
  const auto f = WaveField::calm();
  EXPECT_THROW(WaveProbe(f, {0.0}, {0.0, 1.0}, {0.0}, 0, 0, 0, 0.1), std::invalid_argument);
  EXPECT_THROW(WaveProbe(f, {0.0}, {0.0}, {0.0}, 0, 0, 0, 0.0), std::invalid_argument);
  EXPECT_THROW(WaveProbe(nullptr, {0.0}, {0.0}, {0.0}, 0, 0, 0, 0.1), std::invalid_argument);
  WaveProbe calm(f, {0.0}, {0.0}, {1.0}, 1, 0, 0, 0.1);
  calm.step();
  EXPECT_EQ(calm.kinematics()[0].w, 0.0);
}

}  // namespace
}  // namespace auvdive::ocean
