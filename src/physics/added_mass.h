// Added mass that follows the wetted hull, in MuJoCo 2.2.
//
// The hull's added mass is joint armature (a_x, a_z, a_q on the surge,
// heave and pitch joints), which MuJoCo adds to the diagonal of the mass
// matrix in every mj_step (mj_crb reads m->dof_armature each time; nothing
// is precomputed by mj_setConst). So the plant sets the armature to the
// wetted value a_i = f_i * a_i,full before each step, from the wetted
// fractions f_i at the step's pose (Hydrodynamics::wetted_fractions:
// heave and surge by the wetted volume, pitch by the wetted volume times
// x^2). The added mass stays inside the mass matrix, implicit in the
// acceleration, so the step is as stable as with constant armature: a dry
// hull has its rigid-body mass only and falls at g.
//
// The alternative, the submerged armature with the difference applied as
// an explicit force -(1 - f) a a_prev from the previous step's
// acceleration, iterates a_n = (F - (1 - f) a a_{n-1}) / (m + a): it
// converges (the factor (1 - f) a / (m + a) is below 1/2 for this hull)
// but lags a step and rings at the Nyquist frequency at every jump of the
// load; setting the armature has neither.
//
// A mass that changes with the pose at a fixed velocity changes the
// kinetic energy 1/2 a v^2 by 1/2 da v^2 with no work done. The plant
// therefore applies, on each hull joint, the generalized force
//   Q_i = -1/2 (da_i/dt) v_i,   da_i/dt = (a_i,new - a_i,old) / dt,
// whose power -1/2 sum da_i/dt v_i^2 cancels that change: in calm water
// the wetted added mass then does no work (the energy test checks it).
// It is the energy-consistent part of Lagrange's equations for a kinetic
// energy 1/2 a(q) v^2; the force is explicit but bounded (a damping or
// anti-damping of rate |da/dt| / (2 (m + a)) << 1/dt).
#pragma once

#include <mujoco/mujoco.h>

#include "src/physics/hydrodynamics.h"
#include "src/physics/vehicle_params.h"

namespace auvdive::physics {

// The hull joints' added mass at wetted fractions f: [surge, heave, pitch].
struct WettedAddedMass {
  double a[3] = {0, 0, 0};
};
WettedAddedMass wetted_added_mass(const VehicleParams& p, const Hydrodynamics::WettedFractions& f);

// Writes the wetted added mass into m->dof_armature and the energy
// correction -1/2 (da/dt) v into d->qfrc_applied of the hull joints.
// dt > 0: da/dt from the armature the model held before; dt = 0 (a reset
// or a jump of the pose): no correction.
void set_wetted_added_mass(const VehicleParams& p, const WettedAddedMass& a, double dt, mjModel* m,
                           mjData* d);

}  // namespace auvdive::physics
