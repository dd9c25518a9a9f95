// Depth and pitch sensors: the true outputs plus seeded Gaussian noise,
// optionally delayed by whole control periods.
#pragma once

#include <deque>
#include <random>

#include "controllers/dive_model/dive_model.h"

namespace auvdive {

// Scenario keys sensors.depth_noise_std, sensors.pitch_noise_std_deg,
// sensors.delay_steps.
struct SensorConfig {
  double depth_noise_std = 0.0;  // [m]
  double pitch_noise_std = 0.0;  // [rad]
  int delay_steps = 0;           // measurement delay in control periods
};

class Sensors {
 public:
  Sensors(const SensorConfig& c, std::uint64_t seed)
      : depth_std_(c.depth_noise_std),
        pitch_std_(c.pitch_noise_std),
        delay_(c.delay_steps),
        rng_(seed) {}

  // The measurement [depth, pitch] at this sample of the true state x.
  Vector2 measure(const Vector4& x) {
    Vector2 y(x[kDepth], x[kPitch]);
    // draw both every sample, whatever the std, so that the noise sequence
    // does not depend on which channels are noisy
    y[0] += depth_std_ * normal_(rng_);
    y[1] += pitch_std_ * normal_(rng_);
    if (delay_ == 0) return y;
    queue_.push_back(y);
    if (static_cast<int>(queue_.size()) <= delay_) return queue_.front();
    const Vector2 out = queue_.front();
    queue_.pop_front();
    return out;
  }

 private:
  double depth_std_, pitch_std_;
  int delay_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
  std::deque<Vector2> queue_;
};

}  // namespace auvdive
