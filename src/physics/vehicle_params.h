// The vehicle's hydrodynamic description, read from the MJCF's <custom>
// <numeric> entries and its named bodies, joints and actuators, so that a
// new vehicle needs a new XML file, not a new build.
//
// Positions here are in the SNAME body frame (x forward, z DOWN) about the
// hull body's origin (the nominal centre of gravity); the MJCF itself is
// z-up, and the conversion happens once, in load_vehicle_params.
#pragma once

#include <mujoco/mujoco.h>

#include <array>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

namespace auvdive::physics {

// One elevator plane (a pair of fins on one hinge).
struct FinParams {
  double x = 0, z = 0;       // hinge position, SNAME body frame [m]
  double area = 0;           // planform area of the pair [m^2]
  double lift_slope = 0;     // dCL/dalpha [1/rad]
  double aspect_ratio = 1;   // for the induced drag
  double efficiency = 0.9;   // Oswald factor e
  double cd0 = 0;            // zero-lift drag coefficient
  double stall_angle = 0.4;  // end of the linear range [rad]
  double stall_width = 0.1;  // blend to the post-stall curve [rad]
  int joint_qpos = -1;       // qpos address of the hinge
  int joint_dof = -1;
  int servo = -1;  // position actuator id
};

enum FinIndex : int { kBowFin = 0, kSternFin = 1 };

struct VehicleParams {
  std::string source;  // the MJCF path, for messages
  double water_density = 1025.0;
  double gravity = 9.81;

  // Hull strips (body x forward of the origin, local diameter, length).
  std::vector<double> strip_x, strip_diameter, strip_length;
  double axis_z = 0;            // the hull axis, SNAME body z (down +) [m]
  double cross_flow_cd = 0.65;  // cross-flow drag coefficient on D
  double inertia_cm = 1.95;     // Morison Cm = 1 + Ca on the fluid acceleration
  double axial_cd = 0.2;        // on the frontal area
  double frontal_area = 0.77;   // [m^2]
  // Linear hull lift and damping (body lift, viscous Munk correction),
  // nondimensional on 1/2 rho L^2 u (Z'w), 1/2 rho L^3 u (Z'q, M'w),
  // 1/2 rho L^4 u (M'q).
  double ref_length = 5.94;
  double Zw = 0, Zq = 0, Mw = 0, Mq = 0;

  // Added mass, from the armature of the surge, heave and pitch joints.
  double added_mass_surge = 0, added_mass_heave = 0, added_inertia_pitch = 0;

  // Snorkel mast: a vertical faired strut from base to top (SNAME z, so
  // top < base < 0 above the axis).
  double mast_x = 0, mast_base_z = 0, mast_top_z = 0;
  double mast_section_area = 0;  // horizontal cross-section [m^2]
  double mast_thickness = 0;     // athwartships, the drag reference [m]
  double mast_axial_cd = 0;

  std::array<FinParams, 2> fins;  // [bow, stern]

  // Thruster: a site actuator along the body x axis with a surge-speed
  // PI loop (thrust = PI(u_ref - u) + still-water drag at u_ref).
  int thruster = -1;
  double thrust_kp = 0, thrust_ki = 0, thrust_max = 0;

  // Hull joint addresses.
  int qpos_surge = -1, qpos_heave = -1, qpos_pitch = -1;
  int dof_surge = -1, dof_heave = -1, dof_pitch = -1;

  // Run-time scale factors (perturbations); 1 = as modelled.
  double buoyancy_scale = 1.0;
  double drag_scale = 1.0;  // already folded into the coefficients above
};

// Looks up a loaded model's named objects and numerics; every failure
// throws std::invalid_argument naming `source` and what is missing or
// malformed.
class ModelReader {
 public:
  ModelReader(const mjModel* m, const std::string& source) : m_(m), source_(source) {}

  [[noreturn]] void fail(const std::string& what) const {
    throw std::invalid_argument(source_ + ": " + what);
  }

  std::vector<double> numeric(const char* name, int size = -1) const {
    const int id = mj_name2id(m_, mjOBJ_NUMERIC, name);
    if (id < 0) fail(std::string("missing <custom><numeric name=\"") + name + "\">");
    const int n = m_->numeric_size[id];
    if (size >= 0 && n != size) {
      fail(std::string("numeric \"") + name + "\" needs " + std::to_string(size) + " values, has " +
           std::to_string(n));
    }
    std::vector<double> v(m_->numeric_data + m_->numeric_adr[id],
                          m_->numeric_data + m_->numeric_adr[id] + n);
    for (double x : v) {
      if (!std::isfinite(x)) fail(std::string("numeric \"") + name + "\" is not finite");
    }
    return v;
  }

  double scalar(const char* name) const { return numeric(name, 1)[0]; }

  double positive(const char* name) const {
    const double v = scalar(name);
    if (!(v > 0)) fail(std::string("numeric \"") + name + "\" must be > 0");
    return v;
  }

  int id(mjtObj type, const char* name, const char* kind) const {
    const int i = mj_name2id(m_, type, name);
    if (i < 0) fail(std::string("missing ") + kind + " \"" + name + "\"");
    return i;
  }

  int joint(const char* name, int type) const {
    const int j = id(mjOBJ_JOINT, name, "joint");
    if (m_->jnt_type[j] != type) {
      fail(std::string("joint \"") + name + "\" must be a " +
           (type == mjJNT_SLIDE ? "slide" : "hinge"));
    }
    return j;
  }

 private:
  const mjModel* m_;
  std::string source_;
};

// Reads the parameters of a loaded model. Throws std::invalid_argument
// naming `source` and the missing or malformed numeric, joint, body or
// actuator.
VehicleParams load_vehicle_params(const mjModel* m, const std::string& source);
// The same without the hull's joints (their addresses and armature are
// left unset): the numerics, the elevators and the thruster, which the
// 6-DOF model shares.
VehicleParams load_vehicle_numerics(const mjModel* m, const std::string& source);

// Multiplicative perturbations of a loaded vehicle (1 = as modelled), and
// shifts of the centre of gravity.
struct VehiclePerturbation {
  double mass = 1.0;        // every body's mass and inertia
  double buoyancy = 1.0;    // displaced-volume buoyancy
  double added_mass = 1.0;  // joint armature and the added-mass Coriolis terms
  double drag = 1.0;        // cross-flow, axial, mast and fin profile drag
  double lift = 1.0;        // fin lift slope and the hull's linear terms
  double fin_area = 1.0;
  double cg_x = 0.0;  // forward [m]
  double cg_z = 0.0;  // down [m]
  // The 6-DOF model's (src/physics/hydrodynamics_6dof.h; the vertical-plane
  // model has none of these and ignores them):
  double bg = 1.0;            // BG, by moving the centre of gravity vertically
  double rudder_area = 1.0;   // rudder blades' area
  double roll_damping = 1.0;  // the hull's linear roll damping
};

// Applies a perturbation to the model and its parameters (call before
// making mjData, or call mj_setConst after).
void apply_perturbation(const VehiclePerturbation& p, mjModel* m, VehicleParams* params);

}  // namespace auvdive::physics
