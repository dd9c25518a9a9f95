#include "src/sim/plugin_controller.h"

#include <dlfcn.h>

#include <array>
#include <cstdio>
#include <cstring>
#include <exception>
#include <filesystem>
#include <stdexcept>

#include "src/sim/scenario.h"

namespace auvdive {
namespace {

std::string dl_error() {
  const char* e = dlerror();
  return e ? e : "unknown error";
}

}  // namespace

std::shared_ptr<const PluginLibrary> PluginLibrary::load(const std::string& path,
                                                         const std::string& key) {
  const std::string where = key + ": " + path + ": ";
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    throw ScenarioError(where + "no such file (expected a controller plugin, a shared library)");
  }
  // an absolute path, so that dlopen does not search the library path
  const std::string file = std::filesystem::absolute(path).string();
  std::shared_ptr<PluginLibrary> lib(new PluginLibrary);
  lib->path_ = path;
  lib->handle_ = dlopen(file.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!lib->handle_) throw ScenarioError(where + "cannot load the library: " + dl_error());
  auto symbol = [&](const char* name) {
    dlerror();
    void* f = dlsym(lib->handle_, name);
    if (!f) {
      throw ScenarioError(where + "the library does not export " + name +
                          " (a controller plugin exports auvdive_controller_abi_version, _create, "
                          "_step and _destroy with C linkage)");
    }
    return f;
  };
  const auto version = reinterpret_cast<AbiVersionFn>(symbol("auvdive_controller_abi_version"));
  lib->create = reinterpret_cast<CreateFn>(symbol("auvdive_controller_create"));
  lib->step = reinterpret_cast<StepFn>(symbol("auvdive_controller_step"));
  lib->destroy = reinterpret_cast<DestroyFn>(symbol("auvdive_controller_destroy"));
  const int v = version();
  if (v != AUVDIVE_CONTROLLER_ABI_VERSION) {
    throw ScenarioError(where + "plugin ABI version " + std::to_string(v) + "; this auvdive " +
                        "loads version " + std::to_string(AUVDIVE_CONTROLLER_ABI_VERSION) +
                        " (rebuild the plugin against this controller_plugin.h)");
  }
  return lib;
}

PluginLibrary::~PluginLibrary() {
  if (handle_) dlclose(handle_);
}

PluginController::PluginController(PluginConfig config, std::function<Vector2()> measured)
    : cfg_(std::move(config)), measured_(std::move(measured)) {
  if (!cfg_.library || !measured_) throw std::logic_error("PluginController: no library");
  self_ = create_instance();
}

PluginController::~PluginController() {
  try {
    if (self_) cfg_.library->destroy(self_);
  } catch (...) {
    // a C++ plugin's destroy threw: nothing to report from a destructor
  }
}

void* PluginController::create_instance() const {
  std::array<char, 1024> error{};
  void* self = nullptr;
  try {
    self = cfg_.library->create(cfg_.config_json.c_str(), error.data(), error.size());
  } catch (const std::exception& e) {
    std::snprintf(error.data(), error.size(), "threw: %s", e.what());
  } catch (...) {
    std::snprintf(error.data(), error.size(), "threw an exception");
  }
  if (!self) {
    error.back() = '\0';
    throw ScenarioError(cfg_.key + ": " + cfg_.library->path() + ": the plugin's create failed: " +
                        (error[0] ? error.data() : "(no reason given)"));
  }
  return self;
}

void PluginController::reset() {
  if (!stepped_) return;
  cfg_.library->destroy(self_);
  self_ = nullptr;
  self_ = create_instance();
  stepped_ = false;
}

ControlOutput PluginController::step(const ControlInput& in) {
  auvdive_controller_input pin;
  std::memset(&pin, 0, sizeof pin);
  pin.size = sizeof pin;
  pin.t = in.t;
  pin.period = cfg_.period;
  const Vector2 y = measured_();
  pin.depth = y[0];
  pin.pitch = y[1];
  for (int i = 0; i < 4; ++i) pin.x_est[i] = in.x_hat[i];
  const Vector2 ref = (*in.reference)(in.t);
  pin.depth_ref = ref[0];
  pin.pitch_ref = ref[1];
  pin.u_applied[0] = in.u_prev[kBow];
  pin.u_applied[1] = in.u_prev[kStern];
  pin.bow_limit = cfg_.actuator.bow_limit;
  pin.stern_limit = cfg_.actuator.stern_limit;
  pin.rate_limit = cfg_.actuator.rate_limit;
  pin.pitch_limit = cfg_.outputs.pitch_limit;
  pin.depth_min = cfg_.outputs.depth_min;
  pin.depth_max = cfg_.outputs.depth_max;

  auvdive_controller_output pout;
  std::memset(&pout, 0, sizeof pout);
  pout.size = sizeof pout;
  stepped_ = true;
  int rc = 0;
  try {
    rc = cfg_.library->step(self_, &pin, &pout);
  } catch (const std::exception& e) {
    throw std::runtime_error("plugin " + cfg_.library->path() + " threw: " + e.what());
  } catch (...) {
    throw std::runtime_error("plugin " + cfg_.library->path() + " threw an exception");
  }
  if (rc != 0 || pout.status != 0) {
    pout.message[sizeof pout.message - 1] = '\0';
    throw std::runtime_error("plugin " + cfg_.library->path() + " returned status " +
                             std::to_string(rc != 0 ? rc : pout.status) + ": " +
                             (pout.message[0] ? pout.message : "(no message)"));
  }
  ControlOutput out;
  out.u = Vector2(pout.u_cmd[0], pout.u_cmd[1]);
  out.iterations = pout.iterations;
  out.status = SolveStatus::kOptimal;
  return out;
}

}  // namespace auvdive
