// auvdive render-worst SWEEP_DIR N [--by METRIC] [--quiet]
//
// Renders the N worst runs of a finished sweep directory into
// SWEEP_DIR/worst/<index>/ (see src/sim/sweep_worst.h).
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "src/app/commands.h"
#include "src/app/render_worst.h"
#include "src/render/render_run.h"
#include "src/sim/run.h"
#include "src/sim/sweep_worst.h"

namespace auvdive::app {

int render_worst_runs(const Sweep& sw, const std::string& dir, int n, const std::string& metric,
                      bool quiet) {
  namespace fs = std::filesystem;
  const fs::path runs_path = fs::path(dir) / "runs.jsonl";
  if (!fs::exists(runs_path)) {
    throw ScenarioError(runs_path.string() + ": missing (is " + dir +
                        " a sweep results directory?)");
  }
  const RunsFile runs = read_runs_jsonl(runs_path.string());
  const std::vector<WorstRun> worst = worst_runs(runs.records, metric, n);

  // every run first drawn and checked: a sweep of the paper plant has no
  // trajectory to draw
  std::vector<SweepRun> drawn;
  for (const WorstRun& w : worst) {
    drawn.push_back(make_sweep_run(sw, w.index));
    if (drawn.back().scenario.plant.type != PlantType::kMujoco) {
      throw ScenarioError("--render-worst: run " + std::to_string(w.index) + " of " + sw.name +
                          " has plant.type '" +
                          choice_name("plant.type", drawn.back().scenario.plant.type) +
                          "'; only MuJoCo runs are rendered");
    }
  }

  int status = 0;
  const fs::path worst_dir = fs::path(dir) / "worst";
  fs::create_directories(worst_dir);
  for (size_t i = 0; i < worst.size(); ++i) {
    const std::string out = (worst_dir / std::to_string(worst[i].index)).string();
    if (!quiet) {
      std::printf("worst %zu of %zu: run %ld (%s %g)\n", i + 1, worst.size(), worst[i].index,
                  metric.c_str(), worst[i].value);
      std::fflush(stdout);
    }
    RunOptions ro;
    ro.out_dir = out;
    ro.quiet = quiet;
    ro.progress_label = sw.name + " run " + std::to_string(worst[i].index);
    try {
      const RunOutcome r = execute_run(drawn[i].scenario, ro);
      (void)r;  // a run that stopped early is rendered up to where it stopped
    } catch (const ScenarioError&) {
      throw;
    } catch (const std::exception& e) {
      std::fprintf(stderr, "auvdive: run %ld: %s\n", worst[i].index, e.what());
      status = 1;
      continue;
    }
    render::RenderOptions opt;
    opt.quiet = quiet;
    const int rs = render::render_run_directory(out, opt);
    if (rs != 0) status = rs == 2 && status == 0 ? 2 : 1;
  }
  const fs::path table = worst_dir / "worst.md";
  std::ofstream(table) << worst_runs_table(worst, metric);
  if (!quiet) std::printf("  wrote %s\n", table.string().c_str());
  return status;
}

namespace {

void register_render_worst(CLI::App& app, int* exit_code) {
  struct Args {
    std::string dir;
    int n = 0;
    std::string by = "depth_rmse_settled";
    bool quiet = false;
  };
  auto a = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand(
      "render-worst", "Re-run and render the N worst runs of a finished sweep directory");
  cmd->add_option("sweep_dir", a->dir, "Sweep results directory (sweep.yaml, runs.jsonl)")
      ->required();
  cmd->add_option("n", a->n, "How many runs")->required()->check(CLI::Range(1, 1000));
  cmd->add_option("--by", a->by,
                  "The summary metric that ranks them, largest worst (default "
                  "depth_rmse_settled)");
  cmd->add_flag("--quiet,-q", a->quiet, "No progress bar and no summary on stdout");
  cmd->callback([a, exit_code] {
    const std::string path = (std::filesystem::path(a->dir) / "sweep.yaml").string();
    if (!std::filesystem::exists(path)) {
      throw ScenarioError(path + ": missing (is " + a->dir + " a sweep results directory?)");
    }
    const Sweep sw = load_sweep(path);
    *exit_code = render_worst_runs(sw, a->dir, a->n, a->by, a->quiet);
  });
}

const CommandRegistrar kRenderWorst(72, register_render_worst);

}  // namespace
}  // namespace auvdive::app
