#include "src/sim/mujoco_setup.h"

namespace auvdive {

physics::MujocoPlantConfig mujoco_plant_config(const Scenario& s,
                                               std::shared_ptr<const ocean::WaveField> waves) {
  physics::MujocoPlantConfig c;
  c.model_path = s.model_path();
  c.speed = s.vehicle.speed;
  c.timestep = s.plant.timestep;
  c.integrator = s.plant.integrator;
  c.wave_update_period = s.plant.wave_update_period;
  c.limits.bow_limit = s.constraints.bow_limit;
  c.limits.stern_limit = s.constraints.stern_limit;
  c.limits.rate_limit = s.constraints.fin_rate_limit;
  c.perturb.mass = s.perturb.mass;
  c.perturb.buoyancy = s.perturb.buoyancy;
  c.perturb.added_mass = s.perturb.added_mass;
  c.perturb.drag = s.perturb.drag;
  c.perturb.lift = s.perturb.lift;
  c.perturb.fin_area = s.perturb.fin_area;
  c.perturb.cg_x = s.perturb.cg_x;
  c.perturb.cg_z = s.perturb.cg_z;
  c.waves = std::move(waves);
  // waves.load_scale scales the sea the vehicle feels (kinematics, so the
  // loads follow); the rendered sea is the unscaled WaveField.
  c.wave_scale = s.waves.load_scale;
  return c;
}

std::unique_ptr<Plant> make_mujoco_plant(const Scenario& s,
                                         std::shared_ptr<const ocean::WaveField> waves) {
  return std::make_unique<physics::MujocoPlant>(mujoco_plant_config(s, std::move(waves)));
}

}  // namespace auvdive
