// The paper's Euler model used as the plant: x(k+1) = A x + g(x) + B u + Dw w,
// with elevator servos that saturate and slew-limit the command, and the
// wave load entering through one of two documented mappings.
#pragma once

#include <functional>

#include "controllers/interfaces.h"
#include "src/plant/actuator.h"
#include "src/plant/plant.h"

namespace auvdive {

// The wave heave force and pitch moment [Z, M] (N, N m, SNAME) on the hull
// at time t for the true state x.
using WaveLoadFn = std::function<Vector2(double t, const Vector4& x)>;

enum class WaveLoadMapping {
  // Force over the effective heave mass and moment over the effective pitch
  // inertia, into the w and q rows only: Dw = Ts [1/m 0; 0 1/I; 0 0; 0 0].
  kPhysical,
  // The printed D (1e-4 in all four rows: also into depth and pitch, and as
  // if the effective mass were 1000 kg).
  kPaper,
};

struct PaperPlantConfig {
  DiveModel model;
  ActuatorLimits limits;
  WaveLoadFn wave_load;  // empty: calm water
  WaveLoadMapping mapping = WaveLoadMapping::kPhysical;
  double load_scale = 1.0;        // multiplies the wave load before mapping
  double heave_mass = 5400.0;     // effective heave mass incl. added mass [kg]
  double pitch_inertia = 8900.0;  // effective pitch inertia incl. added [kg m^2]
  // Where the state leaves any physical meaning for this model (advance()
  // then fails, as the MuJoCo plant does on a blow-up): pitch past the
  // vertical, or a depth (either sign) beyond max_abs_depth, about two
  // hundred times the paper's 5 m band.
  double max_abs_pitch = M_PI / 2;  // [rad]
  double max_abs_depth = 1000.0;    // [m]
};

class PaperModelPlant final : public Plant {
 public:
  explicit PaperModelPlant(PaperPlantConfig config);
  std::string name() const override { return "paper"; }
  void reset(const Vector4& x0) override;
  bool advance(const Vector2& u_cmd, double period) override;
  double time() const override { return t_; }
  Vector4 state() const override { return x_; }
  Vector2 fins() const override { return fins_; }
  // The Euler model's elevators are the slew-limited command itself.
  Vector2 applied_input() const override { return fins_; }
  Vector2 wave_load() const override { return load_; }
  std::string failure() const override { return failure_; }
  // The disturbance matrix the chosen mapping uses.
  const Matrix42& disturbance_matrix() const { return Dw_; }

 private:
  PaperPlantConfig cfg_;
  Matrix42 Dw_;
  double t_ = 0.0;
  Vector4 x_ = Vector4::Zero();
  Vector2 fins_ = Vector2::Zero();
  Vector2 load_ = Vector2::Zero();
  std::string failure_;
};

}  // namespace auvdive
