// A C++ plugin whose step throws (what the host must catch at the
// boundary), for auvdive's tests. Creates fine; step throws
// std::runtime_error from t >= 1 s and commands zero before.
#include <stdexcept>

#include "controller_plugin.h"

namespace {
struct Instance {
  int steps = 0;
};
}  // namespace

extern "C" {

int auvdive_controller_abi_version(void) {
  return AUVDIVE_CONTROLLER_ABI_VERSION;
}

void* auvdive_controller_create(const char*, char*, size_t) {
  return new Instance;
}

int auvdive_controller_step(void* self, const auvdive_controller_input* in,
                            auvdive_controller_output* out) {
  ++static_cast<Instance*>(self)->steps;
  if (in->t >= 1.0 - 1e-9) throw std::runtime_error("the C++ test plugin throws on purpose");
  out->u_cmd[0] = out->u_cmd[1] = 0.0;
  return 0;
}

void auvdive_controller_destroy(void* self) {
  delete static_cast<Instance*>(self);
}

}  // extern "C"
