#include "src/physics/mujoco_warnings.h"

#include <mujoco/mujoco.h>

#include <mutex>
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

}  // namespace auvdive::physics
