#include "src/sim/ocean_setup.h"

#include <stdexcept>

namespace auvdive {

std::shared_ptr<const ocean::WaveField> make_wave_field(const Scenario& s) {
  const ocean::SeaSpec& spec = s.waves.sea;
  if (spec.spectrum == ocean::SpectrumType::kNone) return ocean::WaveField::calm();
  try {
    return std::make_shared<const ocean::WaveField>(spec);
  } catch (const std::invalid_argument& e) {
    throw ScenarioError(s.source + ": waves: " + e.what());
  }
}

ocean::HullStrips hull_strips_from(const Scenario& s) {
  try {
    return ocean::make_hull_strips(s.vehicle.length, s.vehicle.diameter, s.waves.strips);
  } catch (const std::invalid_argument& e) {
    throw ScenarioError(s.source + ": vehicle.length, vehicle.diameter, waves.strips: " + e.what());
  }
}

ocean::MorisonCoefficients morison_coefficients_from(const Scenario& s) {
  return {s.waves.drag_coefficient, s.waves.inertia_coefficient};
}

WaveLoadFn paper_plant_wave_load(const Scenario& s, std::shared_ptr<const ocean::WaveField> waves) {
  if (!waves || waves->is_calm()) return {};
  const ocean::HullStrips strips = hull_strips_from(s);
  const ocean::MorisonCoefficients coef = morison_coefficients_from(s);
  const double speed = s.vehicle.speed;
  return [waves = std::move(waves), strips, coef, speed](double t, const Vector4& x) {
    ocean::HullMotion m;
    m.x = speed * t;
    m.depth = x[kDepth];
    m.pitch = x[kPitch];
    m.u = speed;
    m.w = x[kHeaveVel];
    m.q = x[kPitchRate];
    const ocean::HullLoad load = ocean::morison_wave_load(*waves, strips, coef, m, t);
    return Vector2(load.heave_force, load.pitch_moment);
  };
}

}  // namespace auvdive
