// The MJCF vehicle as the closed loop's plant: MuJoCo stepping with the
// hydrodynamics of src/physics, elevator servos that slew-limit the held
// command (the physics enforces what the controller assumes), and a
// thruster whose surge-speed loop holds the vehicle's speed.
#pragma once

#include <mujoco/mujoco.h>

#include <functional>
#include <memory>
#include <string>

#include "controllers/heading/heading_pid.h"
#include "controllers/interfaces.h"
#include "src/ocean/wave_field.h"
#include "src/physics/frames.h"
#include "src/physics/hydrodynamics.h"
#include "src/physics/passive_dispatch.h"
#include "src/physics/vehicle_params.h"
#include "src/plant/plant.h"

namespace auvdive::physics {

struct ModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct DataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};
using ModelPtr = std::unique_ptr<mjModel, ModelDeleter>;
using DataPtr = std::unique_ptr<mjData, DataDeleter>;

// Loads an MJCF file. Throws std::invalid_argument naming the file and
// MuJoCo's message when it does not load.
ModelPtr load_mjcf(const std::string& path);

// The hull's SNAME pose from an mjData and back (the frame conversion of
// src/physics/frames.h applied at the model's joint addresses).
SnamePose read_pose(const VehicleParams& p, const mjData* d);
void write_pose(const VehicleParams& p, const SnamePose& pose, mjData* d);

enum class MujocoIntegrator {
  kEuler,     // semi-implicit Euler (joint damping implicit): the default
  kRk4,       // fourth-order Runge-Kutta
  kImplicit,  // implicit in the velocity (MuJoCo 2.2 does not differentiate mjcb_passive)
  kAsModel,   // whatever the MJCF's <option> says
};

// How MuJoCo steps the vehicle (scenario keys plant.timestep,
// plant.integrator, plant.wave_update_period).
struct MujocoStepSettings {
  double timestep = 0.001;  // MuJoCo step [s]; <= 0 keeps the MJCF's
  MujocoIntegrator integrator = MujocoIntegrator::kEuler;
  double wave_update_period = 0.02;  // [s]; 0 = exact kinematics every evaluation
  // Whether the axial wave inertia (HydroLoads::axial_wave) is applied.
  // Off by default: with it the main job's depth control degrades from
  // 0.25 m to 0.88 m RMSE for a reason not yet understood (issue 15). The
  // wave_surge_force log column reports it either way.
  bool wave_surge_force = false;
};

// The 6-DOF model's rudder servo: deflection and slew limits (scenario keys
// plant.rudder_limit, plant.rudder_rate_limit).
struct RudderSettings {
  double limit = 30.0 * M_PI / 180.0;      // [rad]
  double rate_limit = 5.0 * M_PI / 180.0;  // [rad/s]
};

// Applies the step settings (timestep, integrator) to a loaded and
// perturbed model and makes its data, with the constants recomputed.
// Throws std::invalid_argument naming `path` if MuJoCo cannot allocate it.
DataPtr make_stepping_data(const MujocoStepSettings& step, const std::string& path, mjModel* m);

struct MujocoPlantConfig {
  std::string model_path;
  double speed = 1.832;  // surge speed the thruster holds [m/s]
  MujocoStepSettings step;
  ActuatorLimits limits;  // servo deflection and slew limits
  VehiclePerturbation perturb;
  std::shared_ptr<const ocean::WaveField> waves;  // null: calm water
  double wave_scale = 1.0;    // multiplies the waves' kinematics (and so their loads)
  bool hydrodynamics = true;  // false: MuJoCo alone (gravity, servos, thrust)
  // The 6-DOF model's (src/physics/mujoco_plant_6dof.h); the vertical-plane
  // model ignores them.
  RudderSettings rudder;
  HeadingPidConfig heading;        // its limit is rudder.limit
  double heading_reference = 0.0;  // psi_ref, the course [rad]
};

class MujocoPlant final : public Plant {
 public:
  // Loads, perturbs and registers the vehicle. Throws std::invalid_argument
  // (naming the file) on a model that does not load or lacks a required
  // custom numeric, joint, body or actuator, and on a bad integrator name.
  explicit MujocoPlant(const MujocoPlantConfig& config);
  ~MujocoPlant() override;
  MujocoPlant(const MujocoPlant&) = delete;
  MujocoPlant& operator=(const MujocoPlant&) = delete;

  std::string name() const override { return "mujoco"; }
  void reset(const Vector4& x0) override;
  bool advance(const Vector2& u_cmd, double period) override;
  double time() const override { return data_->time; }
  Vector4 state() const override { return pose().state(); }
  Vector2 fins() const override;
  // The command slew-limited over the whole period (what the servos'
  // references reach, step by step, by the period's end).
  Vector2 applied_input() const override { return applied_; }
  Vector2 wave_load() const override;
  std::string failure() const override { return failure_; }
  // wave_surge_force: the waves' axial load (HydroLoads::wave_surge_force).
  static std::span<const char* const> plant_log_columns();
  std::span<const char* const> log_columns() const override { return plant_log_columns(); }
  void log_values(double* out) const override { out[0] = hydro_->last().wave_surge_force; }
  std::span<const double> configuration() const override {
    return {data_->qpos, static_cast<size_t>(model_->nq)};
  }
  const mjModel* model() const { return model_.get(); }
  const mjData* data() const { return data_.get(); }
  const VehicleParams& params() const { return hydro_->params(); }
  const Hydrodynamics& hydrodynamics() const { return *hydro_; }

  // The full SNAME pose (with surge speed and earth x).
  SnamePose pose() const { return read_pose(params(), data_.get()); }
  // Places the vehicle at a pose with the elevators at `fins` (servos
  // there too) and recomputes the derived quantities; time is kept.
  void set_pose(const SnamePose& pose, const Vector2& fins = Vector2::Zero());
  // The thrust the speed loop commands now [N].
  double thrust() const { return thrust_; }
  double speed_reference() const { return speed_; }
  void set_speed_reference(double u) { speed_ = u; }
  // One MuJoCo step with the command held; false on a physics failure.
  bool step(const Vector2& u_cmd);

 private:
  // Sets failure_ if the step that reached t_after (read before mj_step,
  // which resets the data on a bad qacc) left the state unusable.
  void check_health(double t_after);
  double trim_thrust(const SnamePose& pose) const;
  // Scales the hull's added mass (armature) to its wetted part at the
  // current pose, with the energy correction for a step of dt
  // (src/physics/added_mass.h; dt = 0 after a reset or a jump).
  void follow_wetted_hull(double dt);

  MujocoPlantConfig config_;
  ModelPtr model_;
  DataPtr data_;
  std::unique_ptr<Hydrodynamics> hydro_;
  std::unique_ptr<PassiveRegistration> registration_;
  double speed_;
  Vector2 servo_ref_ = Vector2::Zero();  // slew-limited servo references
  Vector2 applied_ = Vector2::Zero();    // the period's slew-limited command
  double thrust_ff_ = 0, thrust_integral_ = 0, thrust_ = 0;
  std::string failure_;
};

}  // namespace auvdive::physics
