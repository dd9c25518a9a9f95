// The scenario's sea and the paper plant's wave disturbance.
//
// One WaveField per run, built here from waves.* and shared read-only by
// the plant's loads, the buoyancy surface and the rendered sea.
#pragma once

#include <memory>

#include "src/ocean/morison.h"
#include "src/ocean/wave_field.h"
#include "src/plant/paper_plant.h"
#include "src/sim/scenario.h"

namespace auvdive {

// The scenario's sea (s.waves.sea); WaveField::calm() if waves.spectrum is none.
// Throws ScenarioError on a spec the ocean module rejects.
std::shared_ptr<const ocean::WaveField> make_wave_field(const Scenario& s);

// The hull strips of the scenario's vehicle: waves.strips equal strips of
// a plain cylinder vehicle.length x vehicle.diameter (the paper integrates
// Eq. 26-27 with a constant diameter D0 over the length L0).
ocean::HullStrips hull_strips_from(const Scenario& s);

// Cd and Cm from waves.drag_coefficient and waves.inertia_coefficient.
ocean::MorisonCoefficients morison_coefficients_from(const Scenario& s);

// The paper plant's wave load [Z, M] (N, N m; SNAME) at time t for the true
// state x = [w, q, z, theta]: Morison strip loads on hull_strips_from(s)
// with the vehicle's CG at earth x = vehicle.speed * t, depth z, pitch
// theta, heave velocity w and pitch rate q. Only the waves' share
// (ocean::morison_wave_load): the still-water cross-flow drag is left to
// the paper model's own g(x), so it is not counted twice. The mapping
// (physical or paper) and waves.load_scale are applied by PaperModelPlant.
// Returns an empty function for a calm sea.
WaveLoadFn paper_plant_wave_load(const Scenario& s, std::shared_ptr<const ocean::WaveField> waves);

}  // namespace auvdive
