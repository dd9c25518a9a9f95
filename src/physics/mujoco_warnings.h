// MuJoCo's warnings (a bad qacc, a NaN in a model being compiled, ...) go
// through the one process-wide mju_user_warning hook; MuJoCo's default
// handler prints them and appends them to MUJOCO_LOG.TXT in the working
// directory. The program installs auvdive's handler once, before it loads
// any model (src/app/main.cc; load_mjcf makes sure of it too, for library
// users such as the tests), which keeps each thread's last warning in a
// buffer for the plant to read and report in its status instead.
//
// mju_user_error is left alone: MuJoCo ends the process after an error
// whatever the handler does, and its C code cannot be unwound by a C++
// exception.
#pragma once

#include <mujoco/mujoco.h>

#include <string>

namespace auvdive::physics {

// Installs the warning handler (idempotent, thread-safe).
void install_mujoco_warning_handler();
// The last MuJoCo warning text on this thread since the last take ("" if none).
const char* take_mujoco_warning();

// Why the state a step left in d is unusable, or "" if it is usable:
// MuJoCo's bad qpos/qvel/qacc warning counters (it resets the data itself on
// a bad qacc, so the step's end time t_after is read before mj_step and
// given here), then a non-finite qpos, then a non-finite or blown-up
// (|qvel| > 1e3) velocity. Takes this thread's last warning text into the
// message.
std::string physics_health_failure(const mjModel* m, const mjData* d, double t_after);

}  // namespace auvdive::physics
