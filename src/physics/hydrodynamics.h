// The hydrodynamic and hydrostatic loads on one vehicle, evaluated inside
// MuJoCo's step through the process's mjcb_passive dispatcher
// (src/physics/passive_dispatch.h).
//
// Effects, each summed as a wrench about the hull's origin in the SNAME
// body frame:
//   - strip buoyancy against the local wave elevation (partial submergence,
//     smooth as the hull leaves the water) and the mast's;
//   - Morison cross-flow drag on the relative velocity and inertia on the
//     fluid acceleration (ocean::morison_strip_force), on each strip's
//     submerged fraction;
//   - the hull's linear lift and damping (Z'w, Z'q, M'w, M'q) on the flow
//     relative to the water;
//   - the added-mass Coriolis and Munk terms that joint armature (added mass
//     in world axes, see below) leaves out;
//   - axial drag of the hull and the mast;
//   - the axial wave inertia (Froude-Krylov plus the surge added mass's
//     share) on the strips and the mast (ocean::axial_wave_inertia_force);
//   - elevator lift and drag (src/physics/fin_lift.h) with the wave orbital
//     velocity at each fin.
//
// Added mass: armature on the surge, heave and pitch joints puts a_x, a_z,
// a_q on the diagonal of the mass matrix in joint coordinates, i.e. along
// WORLD x and z. A body-frame added mass would have off-diagonal terms
// (a_z - a_x) sin(theta) cos(theta) between surge and heave, missing here
// (about 9 % of a_z - a_x at 5 deg of pitch). The velocity terms of
// body-frame added mass are applied as forces (they need no acceleration):
//   X += -(a_z - a_x) q w,  Z += -(a_z - a_x) u q,  M += (a_z - a_x) u w.
// The armature holds the submerged values; the plant scales it to the
// wetted hull before every step (wetted_fractions below and
// src/physics/added_mass.h), so a dry hull has none.
//
// Wave kinematics change slowly (below 3 rad/s): with a wave update period
// h > 0 they are sampled at the strips every h seconds, one sample ahead at
// the pose predicted from the current velocities, and interpolated
// linearly in time in between (error <= h^2/8 max|d2/dt2|, about
// (h omega_e)^2 / 8 of the amplitude). h = 0 evaluates them at every call.
#pragma once

#include <mujoco/mujoco.h>

#include <memory>
#include <vector>

#include "src/ocean/wave_field.h"
#include "src/physics/frames.h"
#include "src/physics/passive_dispatch.h"
#include "src/physics/vehicle_params.h"

namespace auvdive::physics {

struct HydroLoads {
  BodyWrench total;
  BodyWrench buoyancy;    // hull strips and mast, with gravity left to MuJoCo
  BodyWrench morison;     // cross-flow drag and fluid inertia on the strips
  BodyWrench hull_lift;   // linear Z'w, Z'q, M'w, M'q terms
  BodyWrench added_mass;  // Coriolis and Munk terms of the added mass
  BodyWrench axial;       // hull and mast axial drag
  // Axial wave inertia on the strips and the mast (calm: zero); in total
  // only if the Hydrodynamics applies it (apply_axial_wave).
  BodyWrench axial_wave;
  BodyWrench fins[2];  // [bow, stern]
  // The part of the hull's load that the waves add (calm water: zero):
  // Morison inertia, the change of cross-flow drag and of buoyancy.
  double wave_heave_force = 0;   // Z, down + [N]
  double wave_pitch_moment = 0;  // M, nose-up + [N m]
  // Along the hull axis (X, forward +): the axial wave inertia (applied or
  // not) and the change of the axial drag and of the buoyancy's axial
  // component [N].
  double wave_surge_force = 0;
  double hull_submerged_fraction = 0;  // by volume
  double mast_submerged_length = 0;    // [m]
  double fin_alpha[2] = {0, 0};        // effective angles of attack [rad]
};

class Hydrodynamics final : public PassiveForces {
 public:
  // waves may be null (calm water).
  // wave_scale multiplies the sampled kinematics (elevation, orbital
  // velocity and acceleration): a smaller or larger copy of the same sea.
  // apply_axial_wave false leaves the axial wave inertia (axial_wave) out of
  // total; it is still computed and counted in wave_surge_force.
  Hydrodynamics(VehicleParams params, std::shared_ptr<const ocean::WaveField> waves,
                double wave_update_period, double wave_scale = 1.0, bool apply_axial_wave = true);

  const VehicleParams& params() const { return params_; }
  const ocean::WaveField* waves() const { return waves_.get(); }
  double wave_update_period() const { return period_; }

  // Forgets the sampled wave kinematics (call when time jumps back).
  void reset();

  // The loads at time t for a pose and elevator deflections [bow, stern].
  // Refreshes the wave samples when t leaves the current window.
  HydroLoads loads(double t, const SnamePose& pose, const double fins[2]);
  // The same in still water (no waves), e.g. for the thruster's trim.
  HydroLoads still_water_loads(const SnamePose& pose, const double fins[2]) const;

  // Reads the pose from d, computes the loads at d->time and adds the
  // generalized forces to d->qfrc_passive (the mjcb_passive body).
  void apply(const mjModel* m, mjData* d) override;
  // The loads of the last apply() call.
  const HydroLoads& last() const { return last_; }

  // The water's kinematics at the sample points now (interpolated), for
  // tests: points are the hull strips, then bow fin, stern fin, mast.
  const std::vector<ocean::PointKinematics>& kinematics(double t, const SnamePose& pose);
  // The same sampled at t itself (no interpolation in time).
  std::vector<ocean::PointKinematics> exact_kinematics(double t, const SnamePose& pose) const;
  int num_points() const { return static_cast<int>(point_x_.size()); }

  // How much of the hull's added mass is wet at time t and a pose, from
  // the strips' circle-segment submergence under the local wave surface:
  // `volume` weights each strip by its volume (heave and surge added
  // mass), `pitch` by its volume times x^2 (pitch added inertia about the
  // origin). 1 submerged, 0 dry. Uses (and advances) the same sampled
  // kinematics as loads(), so calling it before the step costs no wave
  // evaluation.
  struct WettedFractions {
    double volume = 1, pitch = 1;
  };
  WettedFractions wetted_fractions(double t, const SnamePose& pose);

 private:
  struct Sample {
    double t = 0;
    std::vector<ocean::PointKinematics> k;
  };
  void sample(double t, const SnamePose& pose, std::vector<ocean::PointKinematics>* out) const;
  HydroLoads compute(const SnamePose& pose, const double fins[2], const ocean::PointKinematics* kin,
                     bool calm) const;

  VehicleParams params_;
  std::shared_ptr<const ocean::WaveField> waves_;
  bool calm_;
  double period_;
  double wave_scale_;
  bool apply_axial_wave_;
  // Sample points, SNAME body frame.
  std::vector<double> point_x_, point_z_;
  int n_strips_;
  // Strip volumes and their second moments about the origin, and the
  // reciprocals of their sums (wetted_fractions).
  std::vector<double> strip_volume_, strip_volume_x2_;
  double inv_volume_ = 0, inv_volume_x2_ = 0;
  double ca_axial_ = 0;  // surge added mass / (rho * hull volume)
  // Fins and mast whose kinematics are interpolated along the hull's strip
  // line (index of the strip aft of them and the weight of the one ahead);
  // the others are evaluated on their own.
  struct OnLine {
    int point, strip;
    double weight;
  };
  std::vector<OnLine> on_line_;
  std::vector<int> off_line_;
  // The interpolation window [a.t, b.t] and the interpolated kinematics.
  Sample a_, b_;
  bool window_valid_ = false;
  // With exact kinematics (period 0): the instant and pose of now_.
  bool exact_valid_ = false;
  double exact_t_ = 0;
  SnamePose exact_pose_;
  // With a window: the instant now_ was interpolated at.
  bool interpolated_ = false;
  double interpolated_t_ = 0;
  std::vector<ocean::PointKinematics> now_;
  HydroLoads last_;
};

}  // namespace auvdive::physics
