#include "src/physics/mujoco_plant.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <mutex>
#include <sstream>
#include <stdexcept>

#include "src/physics/added_mass.h"
#include "src/physics/mujoco_warnings.h"
#include "src/plant/actuator.h"

namespace auvdive::physics {
namespace {

// The MJCF compiler is not known to be thread-safe: load one at a time.
std::mutex& load_mutex() {
  static std::mutex m;
  return m;
}

}  // namespace

ModelPtr load_mjcf(const std::string& path) {
  if (!std::filesystem::is_regular_file(path)) {
    throw std::invalid_argument(path + ": no such MJCF file");
  }
  install_mujoco_warning_handler();  // before any load: no MUJOCO_LOG.TXT
  char error[1024] = "";
  mjModel* m = nullptr;
  {
    std::lock_guard lock(load_mutex());
    m = mj_loadXML(path.c_str(), nullptr, error, sizeof error);
  }
  if (!m) {
    throw std::invalid_argument(path + ": MuJoCo could not load the model: " +
                                (error[0] ? std::string(error) : std::string("unknown error")));
  }
  return ModelPtr(m);
}

SnamePose read_pose(const VehicleParams& p, const mjData* d) {
  MujocoHullCoordinates c;
  for (int i = 0; i < 3; ++i) {
    c.qpos[i] = d->qpos[p.qpos_surge + i];
    c.qvel[i] = d->qvel[p.dof_surge + i];
  }
  return sname_from_mujoco(c);
}

void write_pose(const VehicleParams& p, const SnamePose& pose, mjData* d) {
  const MujocoHullCoordinates c = mujoco_from_sname(pose);
  for (int i = 0; i < 3; ++i) {
    d->qpos[p.qpos_surge + i] = c.qpos[i];
    d->qvel[p.dof_surge + i] = c.qvel[i];
  }
}

DataPtr make_stepping_data(const MujocoStepSettings& step, const std::string& path, mjModel* m) {
  if (step.timestep > 0) m->opt.timestep = step.timestep;
  switch (step.integrator) {
    case MujocoIntegrator::kEuler:
      m->opt.integrator = mjINT_EULER;
      break;
    case MujocoIntegrator::kRk4:
      m->opt.integrator = mjINT_RK4;
      break;
    case MujocoIntegrator::kImplicit:
      m->opt.integrator = mjINT_IMPLICIT;
      break;
    case MujocoIntegrator::kAsModel:
      break;
  }
  DataPtr d(mj_makeData(m));
  if (!d) throw std::invalid_argument(path + ": MuJoCo could not allocate data");
  mj_setConst(m, d.get());
  return d;
}

MujocoPlant::MujocoPlant(const MujocoPlantConfig& config)
    : config_(config), model_(load_mjcf(config.model_path)), speed_(config.speed) {
  mjModel* m = model_.get();
  VehicleParams params = load_vehicle_params(m, config.model_path);
  apply_perturbation(config.perturb, m, &params);
  data_ = make_stepping_data(config.step, config.model_path, m);
  hydro_ = std::make_unique<Hydrodynamics>(std::move(params), config.waves,
                                           config.step.wave_update_period, config.wave_scale,
                                           config.step.wave_surge_force);
  if (config.hydrodynamics) {
    registration_ = std::make_unique<PassiveRegistration>(data_.get(), hydro_.get());
  }
  reset(Vector4::Zero());
}

MujocoPlant::~MujocoPlant() = default;

double MujocoPlant::trim_thrust(const SnamePose& pose) const {
  // The still-water drag at the reference speed, straight and level.
  if (!config_.hydrodynamics) return 0.0;
  SnamePose level = pose;
  level.u = speed_;
  level.w = level.q = 0.0;
  const double zero[2] = {0.0, 0.0};
  const HydroLoads L = hydro_->still_water_loads(level, zero);
  return -(L.axial.X + L.fins[0].X + L.fins[1].X);
}

void MujocoPlant::reset(const Vector4& x0) {
  mjModel* m = model_.get();
  mjData* d = data_.get();
  mj_resetData(m, d);
  write_pose(params(), pose_from_state(x0, speed_), d);
  servo_ref_.setZero();
  applied_.setZero();
  thrust_ff_ = trim_thrust(pose());
  thrust_integral_ = 0.0;
  thrust_ = thrust_ff_;
  d->ctrl[params().thruster] = thrust_;
  hydro_->reset();
  failure_.clear();
  take_mujoco_warning();
  follow_wetted_hull(0.0);
  mj_forward(m, d);
}

void MujocoPlant::follow_wetted_hull(double dt) {
  if (!registration_) return;  // MuJoCo alone: the armature as modelled
  const WettedAddedMass a =
      wetted_added_mass(params(), hydro_->wetted_fractions(data_->time, pose()));
  set_wetted_added_mass(params(), a, dt, model_.get(), data_.get());
}

void MujocoPlant::set_pose(const SnamePose& p, const Vector2& fin_angles) {
  mjData* d = data_.get();
  write_pose(params(), p, d);
  for (int f = 0; f < 2; ++f) {
    const FinParams& fin = params().fins[f];
    d->qpos[fin.joint_qpos] = hinge_from_fin_deflection(fin_angles[f]);
    d->qvel[fin.joint_dof] = 0.0;
    d->ctrl[fin.servo] = hinge_from_fin_deflection(fin_angles[f]);
  }
  servo_ref_ = applied_ = fin_angles;
  thrust_ff_ = trim_thrust(p);
  thrust_integral_ = 0.0;
  hydro_->reset();
  follow_wetted_hull(0.0);
  mj_forward(model_.get(), d);
}

Vector2 MujocoPlant::fins() const {
  const VehicleParams& p = params();
  return {fin_deflection_from_hinge(data_->qpos[p.fins[kBowFin].joint_qpos]),
          fin_deflection_from_hinge(data_->qpos[p.fins[kSternFin].joint_qpos])};
}

std::span<const char* const> MujocoPlant::plant_log_columns() {
  static constexpr const char* kColumns[] = {"wave_surge_force"};
  return kColumns;
}

Vector2 MujocoPlant::wave_load() const {
  const HydroLoads& L = hydro_->last();
  return {L.wave_heave_force, L.wave_pitch_moment};
}

bool MujocoPlant::step(const Vector2& u_cmd) {
  if (!failure_.empty()) return false;
  if (registration_ && !passive_dispatcher_installed()) {
    failure_ =
        "mjcb_passive no longer points at auvdive's dispatcher (something in the process "
        "replaced it): the hydrodynamics would be skipped";
    return false;
  }
  const mjModel* m = model_.get();
  mjData* d = data_.get();
  const VehicleParams& p = params();
  const double dt = m->opt.timestep;
  // Elevators: the held command through the slew limiter to the servos.
  if (!u_cmd.allFinite()) {
    failure_ = "elevator command is not finite at t = " + std::to_string(d->time) + " s";
    return false;
  }
  servo_ref_ = slew_and_saturate(servo_ref_, u_cmd, config_.limits, dt);
  for (int f = 0; f < 2; ++f) d->ctrl[p.fins[f].servo] = hinge_from_fin_deflection(servo_ref_[f]);
  // Thruster: PI on the surge speed around the trim thrust, with the
  // integral frozen while the thrust saturates.
  const double error = speed_ - pose().u;
  const double unclamped = thrust_ff_ + p.thrust_kp * error + p.thrust_ki * thrust_integral_;
  thrust_ = std::clamp(unclamped, -p.thrust_max, p.thrust_max);
  if (thrust_ == unclamped) thrust_integral_ += error * dt;
  d->ctrl[p.thruster] = thrust_;
  // The time this step reaches, read now: on a bad qacc MuJoCo resets the
  // data (time included) inside mj_step.
  const double t_after = d->time + dt;
  follow_wetted_hull(dt);
  mj_step(m, d);
  check_health(t_after);
  if (!failure_.empty()) return false;
  if (substep_hook_) substep_hook_(*this);
  return true;
}

bool MujocoPlant::advance(const Vector2& u_cmd, double period) {
  const double dt = model_->opt.timestep;
  const long steps = std::max(1L, std::lround(period / dt));
  applied_ = slew_and_saturate(applied_, u_cmd, config_.limits, period);
  for (long i = 0; i < steps; ++i) {
    if (!step(u_cmd)) return false;
  }
  return true;
}

void MujocoPlant::check_health(double t_after) {
  const std::string why = physics_health_failure(model_.get(), data_.get(), t_after);
  if (!why.empty()) failure_ = why;
}

}  // namespace auvdive::physics
