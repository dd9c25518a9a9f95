#include "src/physics/mujoco_warnings.h"

#include <mujoco/mujoco.h>

#include <cmath>
#include <mutex>
#include <sstream>
#include <string>

namespace auvdive::physics {
namespace {

thread_local std::string last_warning;

void keep_warning(const char* msg) {
  last_warning = msg ? msg : "";
}

}  // namespace

void install_mujoco_warning_handler() {
  static std::once_flag once;
  std::call_once(once, [] { mju_user_warning = keep_warning; });
}

const char* take_mujoco_warning() {
  thread_local std::string taken;
  taken.swap(last_warning);
  last_warning.clear();
  return taken.c_str();
}

std::string physics_health_failure(const mjModel* m, const mjData* d, double t_after) {
  std::ostringstream os;
  const char* what[] = {"qpos", "qvel", "qacc"};
  const int codes[] = {mjWARN_BADQPOS, mjWARN_BADQVEL, mjWARN_BADQACC};
  for (int i = 0; i < 3; ++i) {
    if (d->warning[codes[i]].number > 0) {
      os << "MuJoCo reported a bad " << what[i] << " (NaN, Inf or huge value) near t = " << t_after
         << " s: the physics blew up";
      const std::string text = take_mujoco_warning();
      if (!text.empty()) os << " (" << text << ")";
      return os.str();
    }
  }
  for (int i = 0; i < m->nq; ++i) {
    if (!std::isfinite(d->qpos[i])) {
      os << "qpos[" << i << "] is not finite at t = " << d->time << " s";
      return os.str();
    }
  }
  for (int i = 0; i < m->nv; ++i) {
    if (!std::isfinite(d->qvel[i]) || std::abs(d->qvel[i]) > 1e3) {
      os << "qvel[" << i << "] = " << d->qvel[i] << " at t = " << d->time
         << " s: the physics blew up";
      return os.str();
    }
  }
  return "";
}

}  // namespace auvdive::physics
