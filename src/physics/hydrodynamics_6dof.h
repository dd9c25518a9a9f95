// The 6-DOF vehicle's hydrodynamic and hydrostatic loads and its added
// mass (models/dolphin_mk2_6dof.xml), evaluated inside MuJoCo's step
// through the process's mjcb_passive dispatcher like the vertical-plane
// model's (src/physics/hydrodynamics.h), whose pieces it reuses: the
// strips' circle-segment buoyancy (buoyancy.h), ocean::morison_strip_force,
// the fin formula (fin_lift.h).
//
// Frames. SNAME throughout: earth NED (x along the course, y starboard, z
// down; the wave field's frame), body x forward, y starboard, z down,
// z-y-x Euler angles roll phi, pitch theta, yaw psi (psi east of north +),
// body velocities nu = [u v w p q r]. MuJoCo's joints are slides along
// world x, y, z (z up, y to port) and hinges yaw (z), pitch (y), roll (x),
// so qpos = [x, -y, -depth, -psi, -theta, phi] and the body velocity is
// nu = J(q) qvel (velocity_jacobian).
//
// Loads, each a body-frame wrench [X Y Z K M N] about the body origin:
//   - strip buoyancy under the local wave surface (partial submergence, at
//     any roll: the sections are circles) and the mast's;
//   - cross-flow drag on each strip on the flow normal to the hull axis
//     (body y and z together: 1/2 rho Cd D dx |v_n| v_n with v_n the
//     fluid's velocity relative to the strip, ocean::morison_strip_force on
//     |v_n|), Morison inertia rho Cm A dx on the fluid's acceleration in y
//     and z, with the wave particle kinematics at the strip projected into
//     the body frame (any heading);
//   - hull lift and damping: the vertical model's Z'w, Z'q, M'w, M'q, and
//     in yaw by the hull's axial symmetry (z -> y, q -> -r, M -> -N):
//     Y'v = Z'w, Y'r = -Z'q, N'v = -M'w, N'r = M'q;
//   - linear roll damping (numeric roll_damping) on the wetted hull;
//   - axial drag of the hull and the mast, and (if applied) the axial wave
//     inertia, as in the vertical model;
//   - mast side force and moment: drag, Froude-Krylov and added-mass inertia
//     on the fluid's sway acceleration over the wetted part of its
//     segments (the mast pierces the surface);
//   - elevator halves (each fin at its span) and rudder blades (upper and
//     lower, each with its own wetting) with fin_force on the flow
//     relative to the water at the fin, so with stall;
//   - the added mass's velocity terms (below).
//
// Added mass. M_A is the body-frame 6x6 added mass about the origin:
// diag(a_x, a_y, a_z, a_p, a_q, a_r) scaled to the wetted hull (surge, sway
// and heave by the wetted volume, pitch and yaw by the wetted volume times
// x^2, like the vertical model), plus each wetted mast segment's sway added
// mass m_j g g^T, g = [0 1 0 -z_j 0 x_mast]. Joint armature cannot hold it
// (it is diagonal in joint coordinates, and the body turns), so apply()
// adds J^T M_A J to MuJoCo's mass matrix d->qM (the hull's 6x6 block, after
// mj_crb) and refactors it (mj_factorM): the added mass is implicit in the
// acceleration at every attitude, for every integrator (Euler's damping
// solve, RK4's stages and the implicit integrator all read d->qM). The
// velocity terms of Kirchhoff's equations are forces, on the velocity
// relative to the water nu_r (nu in calm water):
//   -M_A (dJ/dt qvel)_r - C_A(nu_r) nu_r,  C_A nu = [w x p_A ; w x h_A + v x p_A]
// with [p_A; h_A] = M_A nu_r and (dJ/dt qvel)_r = [-w x v_r ; dE/dt eta_dot]
// (the body velocity's change at zero joint acceleration). The wetted
// M_A changes with the pose: -1/2 (dM_A/dt) nu cancels the kinetic energy
// 1/2 nu^T dM_A nu that no force does (src/physics/added_mass.h). In calm
// water the added mass does no work.
//
// Wave kinematics: sampled at the strips (a line), the mast's segments (a
// line) every wave_update_period seconds at the predicted pose and
// interpolated in time in between (period 0: exact at every call); the
// fins and rudder take the strip line's at their station.
#pragma once

#include <mujoco/mujoco.h>

#include <Eigen/Dense>
#include <array>
#include <memory>
#include <string>
#include <vector>

#include "src/ocean/wave_field.h"
#include "src/physics/frames.h"
#include "src/physics/passive_dispatch.h"
#include "src/physics/vehicle_params.h"

namespace auvdive::physics {

using Matrix6 = Eigen::Matrix<double, 6, 6>;
using Vector6 = Eigen::Matrix<double, 6, 1>;

// The hull's pose and velocity, SNAME.
struct Pose6 {
  double x = 0, y = 0, depth = 0;       // earth NED position of the body origin [m]
  double roll = 0, pitch = 0, yaw = 0;  // phi, theta, psi [rad]
  double u = 0, v = 0, w = 0;           // body velocity [m/s]
  double p = 0, q = 0, r = 0;           // body angular velocity [rad/s]
  // The vertical-plane part (x, depth, pitch, u, w, q).
  SnamePose vertical() const;
  static Pose6 from_vertical(const SnamePose& s);
};

// Body -> earth (NED) rotation Rz(psi) Ry(theta) Rx(phi).
Eigen::Matrix3d body_to_earth(const Pose6& p);

// The hull's six MuJoCo coordinates (qpos and qvel of surge, sway, heave,
// yaw, pitch, roll) and back.
// J (if not null) receives velocity_jacobian at the pose.
Pose6 pose6_from_mujoco(const double qpos[6], const double qvel[6], Matrix6* J = nullptr);
void mujoco_from_pose6(const Pose6& p, double qpos[6], double qvel[6]);
// nu = J qvel for the hull's six MuJoCo dofs at a pose.
Matrix6 velocity_jacobian(const Pose6& p);

// A body-frame wrench [X Y Z K M N] about the origin.
struct Wrench6 {
  Vector6 f = Vector6::Zero();
  // Adds a force F (body) acting at the body point r.
  void add_at(const Eigen::Vector3d& F, const Eigen::Vector3d& r) {
    f.head<3>() += F;
    f.tail<3>() += r.cross(F);
  }
};

// What the 6-DOF model adds to the vertical-plane parameters.
struct Vehicle6dofParams {
  VehicleParams base;  // hull numerics, elevators, thruster (not its joint addresses)
  // Body-frame added mass [a_x a_y a_z a_p a_q a_r] of the submerged hull.
  std::array<double, 6> added_mass{};
  double bg = 0;            // the model's BG [m]
  double roll_damping = 0;  // linear [N m s/rad]
  double mast_chord = 0, mast_side_cd = 0;
  int mast_segments = 4;
  double fin_span_y[2] = {0, 0};  // |y| of each elevator's fins [m]
  FinParams rudder;               // both blades (area is the pair's); hinge at (x, z)
  double rudder_blade_z = 0;      // |z| of each blade's centre from the hinge [m]
  // Hull dofs: qpos and dof address of the first (surge) joint; the six are
  // consecutive, in the order surge, sway, heave, yaw, pitch, roll.
  int qpos0 = -1, dof0 = -1;
};

// Reads a 6-DOF model. Throws std::invalid_argument naming `source` and
// what is missing or malformed.
Vehicle6dofParams load_vehicle_6dof_params(const mjModel* m, const std::string& source);
// True if the model's body "hull" has the joints "sway", "yaw" and "roll".
bool is_six_dof_model(const mjModel* m);
// Applies a perturbation (VehiclePerturbation's vertical-plane fields as
// apply_perturbation does, and bg, rudder_area, roll_damping).
void apply_perturbation_6dof(const VehiclePerturbation& p, mjModel* m, Vehicle6dofParams* params);

struct HydroLoads6 {
  Wrench6 total;
  Wrench6 buoyancy, cross_flow, hull_lift, added_mass, axial, axial_wave, mast_side, roll_damping;
  Wrench6 fins[2];  // [bow, stern], both halves
  Wrench6 rudder;
  // What the waves add to the hull's and the mast's load (the loads with
  // the waves minus the same pose in still water): calm water zero.
  Wrench6 wave;
  double hull_submerged_fraction = 0;  // by volume
  double mast_submerged_length = 0;    // [m]
  double rudder_alpha = 0;             // the lower blade's angle of attack [rad]
};

class Hydrodynamics6dof final : public PassiveForces {
 public:
  // waves may be null (calm). As Hydrodynamics: wave_scale multiplies the
  // kinematics, apply_axial_wave puts the axial wave inertia in total.
  Hydrodynamics6dof(Vehicle6dofParams params, std::shared_ptr<const ocean::WaveField> waves,
                    double wave_update_period, double wave_scale = 1.0,
                    bool apply_axial_wave = true);

  const Vehicle6dofParams& params() const { return params_; }
  void reset();

  // Loads at time t for a pose and deflections [bow, stern, rudder]; the
  // added mass's velocity terms use added_mass() (set_added_mass).
  HydroLoads6 loads(double t, const Pose6& pose, const double deflections[3]);
  HydroLoads6 still_water_loads(const Pose6& pose, const double deflections[3]) const;

  // The wetted added mass M_A at time t and a pose (strips and mast under
  // the local wave surface).
  Matrix6 wetted_added_mass(double t, const Pose6& pose);
  // The added mass the next steps use, and its rate from the one before
  // over dt (dt = 0: a reset or a jump, rate zero).
  void set_added_mass(const Matrix6& a, double dt);
  const Matrix6& added_mass() const { return added_mass_; }

  // The passive callback: loads at d's state into qfrc_passive, J^T M_A J
  // into d->qM (refactored).
  void apply(const mjModel* m, mjData* d) override;
  const HydroLoads6& last() const { return last_; }
  // Whether loads() computes HydroLoads6::wave (a second pass over the
  // strips in still water; zero when off). On by default; the plant turns
  // it off for the physics steps whose loads nobody logs.
  void set_wave_loads_tracked(bool on) { track_wave_ = on; }

  // Water kinematics at the sample points now (strips, mast segments).
  const std::vector<ocean::PointKinematics>& kinematics(double t, const Pose6& pose);
  int num_points() const { return static_cast<int>(point_.size()); }
  int num_strips() const { return n_strips_; }

 private:
  struct OnLine {
    int strip;
    double weight;
  };
  void sample(double t, const Pose6& pose, std::vector<ocean::PointKinematics>* out) const;
  HydroLoads6 compute(const Pose6& pose, const double deflections[3],
                      const ocean::PointKinematics* kin, bool calm) const;
  // The strips' and the mast's loads (buoyancy, cross flow, mast side), for
  // the wave part: with the kinematics and in still water.
  void hull_and_mast(const Pose6& pose, const Eigen::Matrix3d& Rt,
                     const ocean::PointKinematics* kin, bool still, HydroLoads6* L,
                     double* wet_volume, Eigen::Vector3d* water_velocity) const;
  double mast_eta(const ocean::PointKinematics* kin) const;
  double mast_wet_length(const Pose6& pose, double eta) const;
  ocean::PointKinematics on_line(const ocean::PointKinematics* kin, const OnLine& l) const;

  Vehicle6dofParams params_;
  std::shared_ptr<const ocean::WaveField> waves_;
  bool calm_;
  double period_, wave_scale_;
  bool apply_axial_wave_;
  int n_strips_;
  std::vector<Eigen::Vector3d> point_;  // sample points, body frame
  std::vector<double> strip_volume_, strip_volume_x2_;
  double volume_ = 0, volume_x2_ = 0, ca_axial_ = 0;
  OnLine fin_line_[2], rudder_line_;
  Matrix6 added_mass_ = Matrix6::Zero(), added_mass_rate_ = Matrix6::Zero();
  bool added_mass_set_ = false;
  bool track_wave_ = true;
  // Kinematics window (as Hydrodynamics).
  double a_t_ = 0, b_t_ = 0;
  std::vector<ocean::PointKinematics> a_k_, b_k_, now_;
  bool window_valid_ = false, interpolated_ = false;
  double interpolated_t_ = 0;
  HydroLoads6 last_;
};

}  // namespace auvdive::physics
