// MuJoCo 2.2's mjcb_passive is one global function pointer for the whole
// process. This installs a single dispatcher that finds the hydrodynamics
// of the model being stepped in a registry keyed by the mjModel pointer
// (guarded by a shared mutex), so that several simulations, each with its
// own mjModel and mjData, run on several threads at once.
//
// One registered model must be stepped with one mjData at a time (the
// hydrodynamics keep the wave-sample window of that simulation).
#pragma once

#include <mujoco/mujoco.h>

namespace auvdive::physics {

class Hydrodynamics;

// Registers `hydro` for model `m` while alive; installs the dispatcher on
// first use. A callback that was installed before is still called for
// models that are not registered.
class PassiveRegistration {
 public:
  PassiveRegistration(const mjModel* m, Hydrodynamics* hydro);
  ~PassiveRegistration();
  PassiveRegistration(const PassiveRegistration&) = delete;
  PassiveRegistration& operator=(const PassiveRegistration&) = delete;

 private:
  const mjModel* model_;
};

// The number of models registered now (for tests).
int registered_passive_models();

}  // namespace auvdive::physics
