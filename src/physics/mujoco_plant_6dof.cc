#include "src/physics/mujoco_plant_6dof.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "src/physics/mujoco_warnings.h"
#include "src/plant/actuator.h"

namespace auvdive::physics {
namespace {

// One step of the rudder's slew limiter and saturation.
double slew(double from, double to, const RudderSettings& s, double dt) {
  const double target = std::clamp(to, -s.limit, s.limit);
  const double max_move = s.rate_limit * dt;
  return from + std::clamp(target - from, -max_move, max_move);
}

}  // namespace

MujocoPlant6dof::MujocoPlant6dof(const MujocoPlantConfig& config)
    : config_(config),
      model_(load_mjcf(config.model_path)),
      heading_pid_([&] {
        HeadingPidConfig h = config.heading;
        h.limit = config.rudder.limit;
        return h;
      }()),
      speed_(config.speed) {
  mjModel* m = model_.get();
  Vehicle6dofParams params = load_vehicle_6dof_params(m, config.model_path);
  apply_perturbation_6dof(config.perturb, m, &params);
  data_ = make_stepping_data(config.step, config.model_path, m);
  hydro_ = std::make_unique<Hydrodynamics6dof>(std::move(params), config.waves,
                                               config.step.wave_update_period, config.wave_scale,
                                               config.step.wave_surge_force);
  if (config.hydrodynamics) {
    registration_ = std::make_unique<PassiveRegistration>(data_.get(), hydro_.get());
  }
  reset(Vector4::Zero());
}

MujocoPlant6dof::~MujocoPlant6dof() = default;

Pose6 MujocoPlant6dof::pose() const {
  const Vehicle6dofParams& p = params();
  return pose6_from_mujoco(data_->qpos + p.qpos0, data_->qvel + p.dof0);
}

double MujocoPlant6dof::trim_thrust(const Pose6& pose) const {
  if (!config_.hydrodynamics) return 0.0;
  Pose6 level = pose;
  level.u = speed_;
  level.v = level.w = level.p = level.q = level.r = 0.0;
  const double zero[3] = {0.0, 0.0, 0.0};
  const HydroLoads6 L = hydro_->still_water_loads(level, zero);
  return -(L.axial.f[0] + L.fins[0].f[0] + L.fins[1].f[0] + L.rudder.f[0]);
}

void MujocoPlant6dof::follow_wetted_hull(double dt, const Pose6& now) {
  if (!registration_) return;
  hydro_->set_added_mass(hydro_->wetted_added_mass(data_->time, now), dt);
}

void MujocoPlant6dof::reset(const Vector4& x0) {
  mjModel* m = model_.get();
  mjData* d = data_.get();
  mj_resetData(m, d);
  hydro_->reset();
  heading_pid_.reset();
  failure_.clear();
  take_mujoco_warning();
  set_pose(Pose6::from_vertical(pose_from_state(x0, speed_)));
  thrust_ = thrust_ff_;
  d->ctrl[params().base.thruster] = thrust_;
  mj_forward(m, d);
}

void MujocoPlant6dof::set_pose(const Pose6& p, const Vector2& fin_angles, double rudder) {
  mjData* d = data_.get();
  const Vehicle6dofParams& P = params();
  mujoco_from_pose6(p, d->qpos + P.qpos0, d->qvel + P.dof0);
  for (int f = 0; f < 2; ++f) {
    const FinParams& fin = P.base.fins[f];
    d->qpos[fin.joint_qpos] = hinge_from_fin_deflection(fin_angles[f]);
    d->qvel[fin.joint_dof] = 0.0;
    d->ctrl[fin.servo] = hinge_from_fin_deflection(fin_angles[f]);
  }
  d->qpos[P.rudder.joint_qpos] = rudder;
  d->qvel[P.rudder.joint_dof] = 0.0;
  d->ctrl[P.rudder.servo] = rudder;
  servo_ref_ = applied_ = fin_angles;
  rudder_ref_ = rudder_cmd_ = rudder;
  thrust_ff_ = trim_thrust(p);
  thrust_integral_ = 0.0;
  hydro_->reset();
  follow_wetted_hull(0.0, pose());
  mj_forward(model_.get(), d);
}

Vector2 MujocoPlant6dof::fins() const {
  const VehicleParams& p = params().base;
  return {fin_deflection_from_hinge(data_->qpos[p.fins[kBowFin].joint_qpos]),
          fin_deflection_from_hinge(data_->qpos[p.fins[kSternFin].joint_qpos])};
}

double MujocoPlant6dof::rudder() const {
  return data_->qpos[params().rudder.joint_qpos];
}

std::span<const char* const> MujocoPlant6dof::plant_log_columns() {
  static constexpr const char* kColumns[] = {"wave_surge_force",
                                             "roll",
                                             "yaw",
                                             "heading_error",
                                             "rudder",
                                             "rudder_cmd",
                                             "wave_sway_force",
                                             "wave_roll_moment",
                                             "wave_yaw_moment"};
  return kColumns;
}

void MujocoPlant6dof::log_values(double* out) const {
  const HydroLoads6& L = hydro_->last();
  const Pose6 p = pose();
  out[0] = L.wave.f[0];
  out[1] = p.roll;
  out[2] = p.yaw;
  out[3] = wrapped_heading_error(p.yaw, config_.heading_reference);
  out[4] = rudder();
  out[5] = rudder_cmd_;
  out[6] = L.wave.f[1];
  out[7] = L.wave.f[3];
  out[8] = L.wave.f[5];
}

Vector2 MujocoPlant6dof::wave_load() const {
  const HydroLoads6& L = hydro_->last();
  return {L.wave.f[2], L.wave.f[4]};
}

bool MujocoPlant6dof::step(const Vector2& u_cmd) {
  if (!failure_.empty()) return false;
  if (registration_ && !passive_dispatcher_installed()) {
    failure_ =
        "mjcb_passive no longer points at auvdive's dispatcher (something in the process "
        "replaced it): the hydrodynamics would be skipped";
    return false;
  }
  const mjModel* m = model_.get();
  mjData* d = data_.get();
  const Vehicle6dofParams& P = params();
  const double dt = m->opt.timestep;
  if (!u_cmd.allFinite() || !std::isfinite(rudder_cmd_)) {
    failure_ = "elevator or rudder command is not finite at t = " + std::to_string(d->time) + " s";
    return false;
  }
  servo_ref_ = slew_and_saturate(servo_ref_, u_cmd, config_.limits, dt);
  for (int f = 0; f < 2; ++f) {
    d->ctrl[P.base.fins[f].servo] = hinge_from_fin_deflection(servo_ref_[f]);
  }
  rudder_ref_ = slew(rudder_ref_, rudder_cmd_, config_.rudder, dt);
  d->ctrl[P.rudder.servo] = rudder_ref_;
  const Pose6 now = pose();
  const double error = speed_ - now.u;
  const double unclamped =
      thrust_ff_ + P.base.thrust_kp * error + P.base.thrust_ki * thrust_integral_;
  thrust_ = std::clamp(unclamped, -P.base.thrust_max, P.base.thrust_max);
  if (thrust_ == unclamped) thrust_integral_ += error * dt;
  d->ctrl[P.base.thruster] = thrust_;
  const double t_after = d->time + dt;
  follow_wetted_hull(dt, now);
  mj_step(m, d);
  check_health(t_after);
  if (!failure_.empty()) return false;
  if (substep_hook_) substep_hook_(*this);
  return true;
}

bool MujocoPlant6dof::advance(const Vector2& u_cmd, double period) {
  const double dt = model_->opt.timestep;
  const long steps = std::max(1L, std::lround(period / dt));
  applied_ = slew_and_saturate(applied_, u_cmd, config_.limits, period);
  if (heading_hold_) {
    const Pose6 p = pose();
    rudder_cmd_ =
        heading_pid_.command(wrapped_heading_error(p.yaw, config_.heading_reference), p.r, period);
  }
  // Only the period's last step's loads are logged: the others skip the
  // waves' share (a second pass over the strips).
  for (long i = 0; i < steps; ++i) {
    hydro_->set_wave_loads_tracked(i + 1 == steps);
    if (!step(u_cmd)) {
      hydro_->set_wave_loads_tracked(true);
      return false;
    }
  }
  return true;
}

void MujocoPlant6dof::check_health(double t_after) {
  const std::string why = physics_health_failure(model_.get(), data_.get(), t_after);
  if (!why.empty()) failure_ = why;
}

bool mjcf_is_six_dof(const std::string& path) {
  const ModelPtr m = load_mjcf(path);
  return is_six_dof_model(m.get());
}

std::unique_ptr<Plant> make_mujoco_plant(const MujocoPlantConfig& config) {
  if (mjcf_is_six_dof(config.model_path)) return std::make_unique<MujocoPlant6dof>(config);
  return std::make_unique<MujocoPlant>(config);
}

}  // namespace auvdive::physics
