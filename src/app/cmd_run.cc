// auvdive run SCENARIO.yaml [--out DIR] [--set key=value]... [--quiet]
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "src/app/commands.h"
#include "src/sim/run.h"
#include "src/sim/scenario.h"

namespace auvdive::app {
namespace {

struct RunArgs {
  std::string scenario;
  std::string out;
  std::vector<std::string> sets;
  bool quiet = false;
};

int run_command(const RunArgs& a) {
  std::vector<Override> overrides;
  for (const auto& s : a.sets) overrides.push_back(parse_override(s));
  const Scenario s = load_scenario(a.scenario, overrides);
  RunOptions opt;
  opt.out_dir = a.out.empty() ? "renders/" + s.name : a.out;
  opt.quiet = a.quiet;
  opt.progress_label = s.name;
  const RunOutcome r = execute_run(s, opt);
  if (!a.quiet) {
    const auto& m = r.metrics;
    std::printf("%s: %s\n", s.name.c_str(), r.status.c_str());
    std::printf("  depth IAE %.3f m s, settling time %s, depth RMSE after %.0f s %.4f m\n",
                m.depth_iae,
                std::isfinite(m.settling_time) ? (std::to_string(m.settling_time) + " s").c_str()
                                               : "never",
                s.metrics.steady_start, m.depth_rmse_settled);
    std::printf("  max |pitch| %.2f deg, max |bow| %.2f deg, max |stern| %.2f deg, "
                "constraint violations %d\n",
                m.max_abs_pitch * 180 / M_PI, m.max_abs_bow * 180 / M_PI,
                m.max_abs_stern * 180 / M_PI, m.constraint_violations);
    std::printf("  wrote %s\n", opt.out_dir.c_str());
  }
  if (!r.ok) {
    std::fprintf(stderr, "auvdive run: %s: the run stopped: %s (files up to that point are in %s)\n",
                 a.scenario.c_str(), r.status.c_str(), opt.out_dir.c_str());
    return 1;
  }
  return 0;
}

void register_run(CLI::App& app, int* exit_code) {
  auto args = std::make_shared<RunArgs>();
  CLI::App* cmd = app.add_subcommand("run", "Run a scenario and write its run directory");
  cmd->add_option("scenario", args->scenario, "Scenario file (YAML)")->required();
  cmd->add_option("--out", args->out, "Run directory (default renders/<scenario name>)");
  add_set_option(cmd, &args->sets);
  cmd->add_flag("--quiet,-q", args->quiet, "No progress bar and no summary on stdout");
  cmd->callback([args, exit_code] { *exit_code = run_command(*args); });
}

const CommandRegistrar kRun(10, register_run);

}  // namespace
}  // namespace auvdive::app
