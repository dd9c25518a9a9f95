#include "src/physics/passive_dispatch.h"

#include <cstring>
#include <mutex>
#include <shared_mutex>
#include <string>
#include <unordered_map>

namespace auvdive::physics {
namespace {

struct Registry {
  std::shared_mutex mutex;
  std::unordered_map<const mjData*, PassiveForces*> by_data;
  mjfGeneric previous = nullptr;
};

Registry& registry() {
  static Registry r;
  return r;
}

void dispatch(const mjModel* m, mjData* d) {
  Registry& r = registry();
  PassiveForces* hydro = nullptr;
  {
    std::shared_lock lock(r.mutex);
    const auto it = r.by_data.find(d);
    if (it != r.by_data.end()) hydro = it->second;
  }
  if (hydro) {
    hydro->apply(m, d);
  } else if (r.previous) {
    r.previous(m, d);
  }
}

void install_dispatcher() {
  static std::once_flag once;
  std::call_once(once, [] {
    if (mjcb_passive != dispatch) registry().previous = mjcb_passive;
    mjcb_passive = dispatch;
  });
}

}  // namespace

PassiveRegistration::PassiveRegistration(const mjData* d, PassiveForces* hydro) : data_(d) {
  install_dispatcher();
  Registry& r = registry();
  std::unique_lock lock(r.mutex);
  r.by_data[d] = hydro;
}

PassiveRegistration::~PassiveRegistration() {
  Registry& r = registry();
  std::unique_lock lock(r.mutex);
  r.by_data.erase(data_);
}

int registered_passive_models() {
  Registry& r = registry();
  std::shared_lock lock(r.mutex);
  return static_cast<int>(r.by_data.size());
}

bool passive_dispatcher_installed() {
  return mjcb_passive == dispatch;
}

}  // namespace auvdive::physics
