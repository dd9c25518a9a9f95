// The MuJoCo plant of a scenario: plant.model (resolved against the
// scenario's directory), plant.timestep, plant.integrator,
// plant.wave_update_period, vehicle.speed, the constraints' elevator limits
// and slew rate (enforced by the servos), waves.load_scale (scales the
// wave kinematics the vehicle feels) and perturb.* applied to the loaded
// model. The hull's Morison Cd and Cm are the MJCF's (hull_cross_flow_cd,
// hull_inertia_cm), not waves.drag_coefficient / inertia_coefficient,
// which are the paper plant's. The sensors are the loop's, not the plant's.
#pragma once

#include <memory>

#include "src/ocean/wave_field.h"
#include "src/physics/mujoco_plant.h"
#include "src/plant/plant.h"
#include "src/sim/scenario.h"

namespace auvdive {

// The plant configuration a scenario asks for (waves as given; null = calm).
physics::MujocoPlantConfig mujoco_plant_config(const Scenario& s,
                                               std::shared_ptr<const ocean::WaveField> waves);

// Builds the plant. Throws std::invalid_argument with a message naming the
// MJCF file when it does not load or lacks a required custom numeric.
std::unique_ptr<Plant> make_mujoco_plant(const Scenario& s,
                                         std::shared_ptr<const ocean::WaveField> waves);

}  // namespace auvdive
