// The 6-DOF MJCF vehicle (models/dolphin_mk2_6dof.xml) as the closed loop's
// plant: MuJoCo stepping with the 6-DOF hydrodynamics
// (src/physics/hydrodynamics_6dof.h), the elevator servos and the
// thruster's speed loop of the vertical-plane plant, and a rudder servo
// (slew-limited like the elevators) driven by the heading hold
// (controllers/heading/heading_pid.h) at the control period, holding the
// course psi_ref. The Plant interface is the vertical plane's: state() is
// SNAME [w, q, z, theta] (body heave velocity and pitch rate).
#pragma once

#include <memory>
#include <string>

#include "controllers/heading/heading_pid.h"
#include "src/physics/hydrodynamics_6dof.h"
#include "src/physics/mujoco_plant.h"

namespace auvdive::physics {

class MujocoPlant6dof final : public Plant {
 public:
  // Throws std::invalid_argument (naming the file) as MujocoPlant does.
  explicit MujocoPlant6dof(const MujocoPlantConfig& config);
  ~MujocoPlant6dof() override;
  MujocoPlant6dof(const MujocoPlant6dof&) = delete;
  MujocoPlant6dof& operator=(const MujocoPlant6dof&) = delete;

  std::string name() const override { return "mujoco"; }
  void reset(const Vector4& x0) override;
  bool advance(const Vector2& u_cmd, double period) override;
  double time() const override { return data_->time; }
  Vector4 state() const override { return pose().vertical().state(); }
  Vector2 fins() const override;
  Vector2 applied_input() const override { return applied_; }
  // The waves' heave force and pitch moment on the hull and mast (body).
  Vector2 wave_load() const override;
  std::string failure() const override { return failure_; }
  // wave_surge_force, roll, yaw, heading_error, rudder, rudder_cmd,
  // wave_sway_force, wave_roll_moment, wave_yaw_moment (HELPERS' contract:
  // SI, radians, SNAME).
  static std::span<const char* const> plant_log_columns();
  std::span<const char* const> log_columns() const override { return plant_log_columns(); }
  void log_values(double* out) const override;
  std::span<const double> configuration() const override {
    return {data_->qpos, static_cast<size_t>(model_->nq)};
  }

  const mjModel* model() const { return model_.get(); }
  const mjData* data() const { return data_.get(); }
  const Vehicle6dofParams& params() const { return hydro_->params(); }
  const Hydrodynamics6dof& hydrodynamics() const { return *hydro_; }
  Hydrodynamics6dof& hydrodynamics() { return *hydro_; }

  Pose6 pose() const;
  // Places the vehicle at a pose, elevators at fins, rudder at `rudder`
  // (servos there too); time is kept.
  void set_pose(const Pose6& pose, const Vector2& fins = Vector2::Zero(), double rudder = 0.0);
  // The vertical-plane pose with everything lateral zero (identify).
  void set_pose(const SnamePose& pose, const Vector2& fins = Vector2::Zero()) {
    set_pose(Pose6::from_vertical(pose), fins);
  }
  double rudder() const;                                 // applied [rad]
  double rudder_command() const { return rudder_cmd_; }  // commanded [rad]
  // false: the rudder is held at rudder_command() (set_rudder_command).
  void set_heading_hold(bool on) { heading_hold_ = on; }
  void set_rudder_command(double r) { rudder_cmd_ = r; }
  double thrust() const { return thrust_; }
  // One MuJoCo step with the commands held; false on a physics failure.
  bool step(const Vector2& u_cmd);

 private:
  void check_health(double t_after);
  double trim_thrust(const Pose6& pose) const;
  void follow_wetted_hull(double dt, const Pose6& now);

  MujocoPlantConfig config_;
  ModelPtr model_;
  DataPtr data_;
  std::unique_ptr<Hydrodynamics6dof> hydro_;
  std::unique_ptr<PassiveRegistration> registration_;
  HeadingPid heading_pid_;
  bool heading_hold_ = true;
  double speed_;
  Vector2 servo_ref_ = Vector2::Zero(), applied_ = Vector2::Zero();
  double rudder_ref_ = 0, rudder_cmd_ = 0;
  double thrust_ff_ = 0, thrust_integral_ = 0, thrust_ = 0;
  std::string failure_;
};

// The plant for an MJCF: MujocoPlant6dof when the model's hull has the
// 6-DOF joints (is_six_dof_model), MujocoPlant otherwise. Throws
// std::invalid_argument as their constructors do.
std::unique_ptr<Plant> make_mujoco_plant(const MujocoPlantConfig& config);
// Whether the MJCF file is a 6-DOF model (loads it).
bool mjcf_is_six_dof(const std::string& path);

}  // namespace auvdive::physics
