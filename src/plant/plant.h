// The plant the closed loop drives: the paper's Euler model or the MuJoCo
// vehicle. The loop does not know which.
#pragma once

#include <functional>
#include <span>
#include <string>

#include "controllers/dive_model/dive_model.h"

namespace auvdive {

class Plant {
 public:
  // Called after every internal step of advance() (MuJoCo: each physics
  // step; the paper plant: once per period); it reads what it needs
  // through the plant's accessors (time(), state(), fins(), configuration()).
  using SubstepHook = std::function<void(const Plant&)>;

  virtual ~Plant() = default;
  virtual std::string name() const = 0;
  // Start from the true state x0 (SNAME [w, q, z, theta]) at t = 0, with
  // the elevators at zero.
  virtual void reset(const Vector4& x0) = 0;
  // Advance by one control period, holding the elevator command u_cmd
  // ([bow, stern], rad; zero-order hold). Returns false if the physics
  // failed (NaN, blow-up); failure() then says why.
  virtual bool advance(const Vector2& u_cmd, double period) = 0;
  virtual double time() const = 0;
  // True state, SNAME [heave velocity, pitch rate, depth, pitch].
  virtual Vector4 state() const = 0;
  // The elevator deflections actually applied now ([bow, stern], rad).
  virtual Vector2 fins() const = 0;
  // The input the elevators were driven with over the last period: the
  // command slew-limited and saturated by the servo model
  // (src/plant/actuator.h), the u(k) a discrete-time model of the loop
  // takes ([bow, stern], rad; zero after reset).
  virtual Vector2 applied_input() const = 0;
  // The wave heave force and pitch moment on the hull at the current time
  // (SNAME: force down +, moment nose-up +; N and N m).
  virtual Vector2 wave_load() const = 0;
  virtual std::string failure() const = 0;
  // The plant's own log columns after the common ones (at most
  // kMaxPlantLogColumns; the paper plant has none), and their values now.
  virtual std::span<const char* const> log_columns() const { return {}; }
  virtual void log_values(double* out) const { (void)out; }
  static constexpr int kMaxPlantLogColumns = 12;
  // The generalized coordinates a renderer replays (MuJoCo's qpos); empty
  // for a plant with nothing to draw.
  virtual std::span<const double> configuration() const { return {}; }

  void set_substep_hook(SubstepHook hook) { substep_hook_ = std::move(hook); }

 protected:
  SubstepHook substep_hook_;
};

}  // namespace auvdive
