// Wave kinematics at a fixed set of points, stepped in time by a phasor
// recurrence: each component's phasor at each point is rotated by
// e^{i omega_e dt} per step instead of calling trigonometric functions,
// and re-anchored from the WaveField every `reanchor_steps` steps so that
// rounding cannot accumulate without bound.
//
// The points are fixed in a frame moving over the earth at constant
// velocity (vx, vy), e.g. sensors on a vehicle running at constant speed
// and depth; each component is then seen at its encounter frequency
// omega_e = omega - k (vx cos(heading) + vy sin(heading)).
//
// A WaveProbe is mutable state (one per user); the WaveField it reads is
// shared.
#pragma once

#include <memory>
#include <vector>

#include "src/ocean/wave_field.h"

namespace auvdive::ocean {

class WaveProbe {
 public:
  // Point p is at earth (x[p] + vx t, y[p] + vy t) and depth[p] (down +,
  // clamped at 0 above the mean surface) at time t. The probe starts at
  // t0 and advances by dt per step(). reanchor_steps = 0: never re-anchor.
  // Throws std::invalid_argument if the arrays differ in length, dt <= 0
  // or reanchor_steps < 0.
  WaveProbe(std::shared_ptr<const WaveField> waves, std::vector<double> x, std::vector<double> y,
            std::vector<double> depth, double vx, double vy, double t0, double dt,
            int reanchor_steps = 1000);

  // The time of kinematics(): t0 + steps * dt.
  double time() const { return t0_ + static_cast<double>(steps_) * dt_; }
  long long steps() const { return steps_; }
  int size() const { return static_cast<int>(x_.size()); }
  // The kinematics at the points at time().
  const std::vector<PointKinematics>& kinematics() const { return out_; }
  // Advances by dt.
  void step();

 private:
  void anchor();  // phasors straight from the WaveField at time()
  void evaluate();

  std::shared_ptr<const WaveField> waves_;
  std::vector<double> x_, y_, depth_;
  double vx_, vy_, t0_, dt_;
  int reanchor_steps_;
  long long steps_ = 0;
  int n_ = 0;  // components, padded
  // Per component (padded with zero-amplitude ones): omega and the step
  // rotation e^{i omega_e dt}.
  std::vector<double> omega_, rot_re_, rot_im_;
  // Per point and component (point-major): phasor a e^{i psi}, and the
  // decay omega e^{-k d}.
  std::vector<double> q_re_, q_im_, decay_;
  std::vector<PointKinematics> out_;
};

}  // namespace auvdive::ocean
