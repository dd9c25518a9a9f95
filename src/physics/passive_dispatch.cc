#include "src/physics/passive_dispatch.h"

#include <cstring>
#include <mutex>
#include <shared_mutex>
#include <string>
#include <unordered_map>

#include "src/physics/hydrodynamics.h"

namespace auvdive::physics {
namespace {

struct Registry {
  std::shared_mutex mutex;
  std::unordered_map<const mjModel*, Hydrodynamics*> by_model;
  mjfGeneric previous = nullptr;
};

Registry& registry() {
  static Registry r;
  return r;
}

void dispatch(const mjModel* m, mjData* d) {
  Registry& r = registry();
  Hydrodynamics* hydro = nullptr;
  {
    std::shared_lock lock(r.mutex);
    const auto it = r.by_model.find(m);
    if (it != r.by_model.end()) hydro = it->second;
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

PassiveRegistration::PassiveRegistration(const mjModel* m, Hydrodynamics* hydro) : model_(m) {
  install_dispatcher();
  Registry& r = registry();
  std::unique_lock lock(r.mutex);
  r.by_model[m] = hydro;
}

PassiveRegistration::~PassiveRegistration() {
  Registry& r = registry();
  std::unique_lock lock(r.mutex);
  r.by_model.erase(model_);
}

int registered_passive_models() {
  Registry& r = registry();
  std::shared_lock lock(r.mutex);
  return static_cast<int>(r.by_model.size());
}

}  // namespace auvdive::physics
