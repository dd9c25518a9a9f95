// The two interfaces the closed loop calls once per control period, with
// plain Eigen vectors in and out. State lives in the objects and can be
// reset; nothing here reads files or clocks.
#pragma once

#include <cmath>
#include <functional>
#include <memory>
#include <string>

#include "controllers/dive_model/dive_model.h"

namespace auvdive {

class Observer {
 public:
  virtual ~Observer() = default;
  virtual std::string name() const = 0;
  // Restart from the estimate x0 (the observer's own initial guess).
  virtual void reset(const Vector4& x0) = 0;
  // The estimate x_hat(k) given the measurement y(k) = [depth, pitch] (with
  // sensor noise).
  virtual Vector4 estimate(const Vector2& y) = 0;
  // Advance the observer's internal state to k+1 with the input u(k) that
  // was applied over [k, k+1) ([bow, stern], radians).
  virtual void propagate(const Vector2& u) = 0;
};

// Status of one controller step; QP-based controllers fill it in, others
// report kOptimal.
enum class SolveStatus {
  kOptimal,        // solved to tolerance, every constraint holds
  kSoft,           // output bounds were relaxed (slack > 0), inputs and rates hard
  kApproximate,    // iteration cap reached; see max_violation
  kInfeasible,     // hard bounds contradict each other; a safe move was applied
  kFallback,       // the solver failed; the previous plan's next move was applied
  kUnconstrained,  // the unconstrained optimum satisfied every constraint
  kExternal,       // no solver ran: the command came from outside the loop
};
const char* solve_status_name(SolveStatus s);

// A depth and pitch reference as a function of time: [depth_ref, pitch_ref].
using ReferenceFn = std::function<Vector2(double t)>;

struct ControlInput {
  double t = 0.0;                          // time of sample k [s]
  Vector4 x_hat;                           // estimate at k (SNAME)
  Vector2 u_prev;                          // input applied over [k-1, k) ([bow, stern], rad)
  const ReferenceFn* reference = nullptr;  // reference at any time (preview)
};

struct ControlOutput {
  Vector2 u = Vector2::Zero();  // input to apply over [k, k+1)
  SolveStatus status = SolveStatus::kOptimal;
  int iterations = 0;          // QP / SQP iterations this sample
  double max_violation = 0.0;  // largest constraint violation of the returned plan
};

// Limits every controller respects, in SI units (radians).
struct ActuatorLimits {
  double bow_limit = 30.0 * M_PI / 180.0;
  double stern_limit = 25.0 * M_PI / 180.0;
  double rate_limit = 5.0 * M_PI / 180.0;  // rad/s, per elevator
  Vector2 deflection_limit() const { return {bow_limit, stern_limit}; }
};

struct OutputLimits {
  double pitch_limit = 5.0 * M_PI / 180.0;  // |theta| <= pitch_limit
  double depth_min = 0.0;
  double depth_max = 5.0;
};

class Controller {
 public:
  virtual ~Controller() = default;
  virtual std::string name() const = 0;
  virtual void reset() = 0;
  virtual ControlOutput step(const ControlInput& in) = 0;
};

}  // namespace auvdive
