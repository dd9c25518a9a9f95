// A controller in a shared library (controllers/controller_plugin.h),
// behind the Controller interface: controller.type plugin.
//
// PluginLibrary is the loaded library (dlopen, its four functions, the
// checked ABI version), shared read-only by every run that names it;
// PluginController is one instance of the plugin's controller (create ..
// destroy), one per ClosedLoop, so a sweep with --jobs N runs N instances
// at once. A plugin must therefore keep no global state.
#pragma once

#include <functional>
#include <memory>
#include <string>

#include "controllers/controller_plugin.h"
#include "controllers/interfaces.h"

namespace auvdive {

class PluginLibrary {
 public:
  // Loads `path` (RTLD_NOW | RTLD_LOCAL) and resolves the four functions.
  // Throws ScenarioError naming `key` (the scenario key that gave the
  // path) and the library for a missing file, a library that does not
  // load, a missing function or an ABI version other than
  // AUVDIVE_CONTROLLER_ABI_VERSION.
  static std::shared_ptr<const PluginLibrary> load(const std::string& path, const std::string& key);
  ~PluginLibrary();
  PluginLibrary(const PluginLibrary&) = delete;
  PluginLibrary& operator=(const PluginLibrary&) = delete;

  const std::string& path() const { return path_; }

  using AbiVersionFn = int (*)();
  using CreateFn = void* (*)(const char*, char*, size_t);
  using StepFn = int (*)(void*, const auvdive_controller_input*, auvdive_controller_output*);
  using DestroyFn = void (*)(void*);
  CreateFn create = nullptr;
  StepFn step = nullptr;
  DestroyFn destroy = nullptr;

 private:
  PluginLibrary() = default;
  std::string path_;
  void* handle_ = nullptr;
};

struct PluginConfig {
  std::shared_ptr<const PluginLibrary> library;
  std::string config_json = "{}";              // handed to create
  std::string key = "controller.plugin.path";  // named in messages
  double period = 0.1;                         // control period [s]
  ActuatorLimits actuator;
  OutputLimits outputs;  // the true limits (no back-off)
};

class PluginController final : public Controller {
 public:
  // Creates the plugin's instance. Throws ScenarioError with the plugin's
  // reason, naming the key and the library, if create fails.
  // `measured` returns the measurement [depth, pitch] (m, rad) of the
  // sample being decided (ControlInput carries only the estimate).
  PluginController(PluginConfig config, std::function<Vector2()> measured);
  ~PluginController() override;
  PluginController(const PluginController&) = delete;
  PluginController& operator=(const PluginController&) = delete;

  std::string name() const override { return "plugin"; }
  // A fresh instance (destroy, create) unless no step ran since the last.
  void reset() override;
  // Calls the plugin's step. Throws std::runtime_error with the plugin's
  // message for a nonzero status and with the exception's text for an
  // exception thrown across the boundary (ClosedLoop stops the run with
  // it); a NaN or infinite command is returned as is (ClosedLoop stops).
  ControlOutput step(const ControlInput& in) override;

 private:
  void* create_instance() const;

  PluginConfig cfg_;
  std::function<Vector2()> measured_;
  void* self_ = nullptr;
  bool stepped_ = false;
};

}  // namespace auvdive
