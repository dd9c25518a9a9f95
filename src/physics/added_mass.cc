#include "src/physics/added_mass.h"

namespace auvdive::physics {

WettedAddedMass wetted_added_mass(const VehicleParams& p, const Hydrodynamics::WettedFractions& f) {
  WettedAddedMass w;
  w.a[0] = f.volume * p.added_mass_surge;
  w.a[1] = f.volume * p.added_mass_heave;
  w.a[2] = f.pitch * p.added_inertia_pitch;
  return w;
}

void set_wetted_added_mass(const VehicleParams& p, const WettedAddedMass& a, double dt, mjModel* m,
                           mjData* d) {
  const int dofs[3] = {p.dof_surge, p.dof_heave, p.dof_pitch};
  for (int i = 0; i < 3; ++i) {
    const int dof = dofs[i];
    const double rate = dt > 0 ? (a.a[i] - m->dof_armature[dof]) / dt : 0.0;
    m->dof_armature[dof] = a.a[i];
    d->qfrc_applied[dof] = -0.5 * rate * d->qvel[dof];
  }
}

}  // namespace auvdive::physics
