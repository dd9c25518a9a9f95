// The heading hold on the rudder: a PID on the heading error with the
// derivative on the measured yaw rate (no kick when the reference steps),
// the rudder's deflection limit and conditional-integration anti-windup.
//
//   rudder = -(kp e + ki int(e) + kd r),   e = psi - psi_ref wrapped to (-pi, pi]
//
// Positive rudder turns the nose to starboard (psi grows), so a positive
// error (nose to starboard of the course) asks for negative rudder.
#pragma once

namespace auvdive {

struct HeadingPidConfig {
  double kp = 2.0;                    // [rad rudder / rad]
  double ki = 0.05;                   // [1/s]
  double kd = 6.0;                    // [s]
  double limit = 0.5235987755982988;  // |rudder| [rad], the rudder's deflection limit
  double integral_limit = 0.5;        // |int(e)| [rad s]
};

// The heading error psi - psi_ref wrapped to (-pi, pi].
double wrapped_heading_error(double psi, double psi_ref);

class HeadingPid {
 public:
  explicit HeadingPid(HeadingPidConfig config) : cfg_(config) {}
  void reset() { integral_ = 0.0; }
  // The rudder command for a heading error e [rad] and yaw rate r [rad/s]
  // over a control period dt [s].
  double command(double e, double r, double dt);

 private:
  HeadingPidConfig cfg_;
  double integral_ = 0.0;
};

}  // namespace auvdive
