#include "src/sim/ocean_setup.h"

#include <stdexcept>

namespace auvdive {

ocean::SeaSpec sea_spec_from(const Scenario& s) {
  const ScenarioWaves& w = s.waves;
  ocean::SeaSpec spec;
  if (!ocean::parse_spectrum(w.spectrum, &spec.spectrum)) {
    throw ScenarioError(s.source + ": waves.spectrum: unknown spectrum '" + w.spectrum +
                        "'; expected none, pierson-moskowitz or jonswap");
  }
  if (!ocean::parse_period_convention(w.period_convention, &spec.convention)) {
    throw ScenarioError(s.source + ": waves.period_convention: unknown convention '" +
                        w.period_convention + "'; expected peak, mean or zero-crossing");
  }
  spec.significant_height = w.significant_height;
  spec.period = w.peak_period;
  spec.jonswap_gamma = w.jonswap_gamma;
  spec.heading = w.encounter_angle;
  spec.components = w.components;
  spec.omega_min = w.omega_min;
  spec.omega_max = w.omega_max;
  spec.seed = static_cast<std::uint64_t>(w.seed);
  return spec;
}

std::shared_ptr<const ocean::WaveField> make_wave_field(const Scenario& s) {
  const ocean::SeaSpec spec = sea_spec_from(s);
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
