// MuJoCo 2.2's mjcb_passive is one global function pointer for the whole
// process. This installs a single dispatcher that finds the hydrodynamics
// of the simulation being stepped in a registry keyed by its mjData
// (guarded by a shared mutex), so that several simulations run on several
// threads at once, with their own models or several mjData of one model
// (each mjData has its own hydrodynamics: they keep the wave-sample
// window of their simulation).
#pragma once

#include <mujoco/mujoco.h>

namespace auvdive::physics {

// What the dispatcher calls for a registered simulation: adds its forces
// to d->qfrc_passive (and may complete the mass matrix, see
// src/physics/hydrodynamics_6dof.h).
class PassiveForces {
 public:
  virtual ~PassiveForces() = default;
  virtual void apply(const mjModel* m, mjData* d) = 0;
};

// Registers `hydro` (the vertical-plane or the 6-DOF hydrodynamics) for the simulation `d` while
// alive; installs the dispatcher on first use. A callback that was installed before is still called
// for simulations that are not registered.
class PassiveRegistration {
 public:
  PassiveRegistration(const mjData* d, PassiveForces* hydro);
  ~PassiveRegistration();
  PassiveRegistration(const PassiveRegistration&) = delete;
  PassiveRegistration& operator=(const PassiveRegistration&) = delete;

 private:
  const mjData* data_;
};

// The number of simulations registered now (for tests).
int registered_passive_models();
// Whether mjcb_passive is still the dispatcher (something else in the
// process may have replaced it, and the hydrodynamics would be skipped).
bool passive_dispatcher_installed();

}  // namespace auvdive::physics
