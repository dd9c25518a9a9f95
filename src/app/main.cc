// auvdive: depth and pitch control of an AUV near the sea surface.
#include <algorithm>
#include <cstdio>
#include <exception>
#include <string>

#include "src/app/commands.h"
#include "src/physics/mujoco_warnings.h"
#include "src/sim/scenario.h"

namespace auvdive::app {
namespace {

struct Entry {
  int order;
  RegisterFn fn;
};

std::vector<Entry>& registry() {
  static std::vector<Entry> r;
  return r;
}

}  // namespace

CommandRegistrar::CommandRegistrar(int order, RegisterFn fn) {
  registry().push_back({order, fn});
}

std::vector<RegisterFn> registered_commands() {
  std::vector<Entry> r = registry();
  std::stable_sort(r.begin(), r.end(),
                   [](const Entry& a, const Entry& b) { return a.order < b.order; });
  std::vector<RegisterFn> out;
  for (const Entry& e : r) out.push_back(e.fn);
  return out;
}

void add_set_option(CLI::App* cmd, std::vector<std::string>* sets) {
  cmd->add_option("--set", *sets, "Override a scenario key: key.path=value (repeatable)")
      ->take_all()
      ->allow_extra_args(false);
}

}  // namespace auvdive::app

int main(int argc, char** argv) {
  using namespace auvdive;
  // MuJoCo's warnings go to auvdive's handler before any model is loaded
  // (MuJoCo's own writes MUJOCO_LOG.TXT into the working directory).
  physics::install_mujoco_warning_handler();
  CLI::App app{
      "auvdive: depth and pitch control of an autonomous underwater vehicle near the "
      "sea surface (ROSO, PC-NMOL, FOSO, NPC; paper model or MuJoCo physics)"};
  app.set_version_flag("--version", AUVDIVE_VERSION);
  app.require_subcommand(1);
  int exit_code = 0;
  for (app::RegisterFn fn : app::registered_commands()) fn(app, &exit_code);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // No subcommand, or a word that is none: name it and list them.
    if (app.get_subcommands().empty() &&
        (e.get_name() == "RequiredError" || e.get_name() == "ExtrasError")) {
      std::string names;
      for (const CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; })) {
        names += (names.empty() ? "" : ", ") + sub->get_name();
      }
      std::string given;
      for (int i = 1; i < argc && given.empty(); ++i) {
        if (argv[i][0] != '-') given = argv[i];
      }
      if (given.empty()) {
        std::fprintf(stderr, "auvdive: a subcommand is required; expected one of: %s\n",
                     names.c_str());
      } else {
        std::fprintf(stderr, "auvdive: unknown subcommand '%s'; expected one of: %s\n",
                     given.c_str(), names.c_str());
      }
      std::fprintf(stderr, "Run with --help for more information.\n");
      return 2;
    }
    const int rc = app.exit(e);
    return rc == 0 ? 0 : 2;
  } catch (const ScenarioError& e) {
    std::fprintf(stderr, "auvdive: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "auvdive: error: %s\n", e.what());
    return 1;
  }
  return exit_code;
}
