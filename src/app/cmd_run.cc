// auvdive run SCENARIO.yaml [--out DIR] [--set key=value]... [--render [--fps F]
//             [--size WxH] [--camera C] [--frames]] [--quiet]
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "src/app/commands.h"
#include "src/render/render_run.h"
#include "src/sim/interrupt.h"
#include "src/sim/run.h"
#include "src/sim/run_directory.h"
#include "src/sim/scenario.h"

namespace auvdive::app {
namespace {

struct RunArgs {
  std::string scenario;
  std::string out;
  std::vector<std::string> sets;
  bool quiet = false;
  bool render = false;
  double fps = 0;
  std::string size;
  std::string camera;
  bool frames = false;
};

int run_command(const RunArgs& a) {
  install_interrupt_handlers();  // SIGINT/SIGTERM stop the run with status "interrupted"
  std::vector<Override> overrides;
  for (const auto& s : a.sets) overrides.push_back(parse_override(s));
  // the render options are scenario keys, so the trajectory is recorded at
  // the frame rate the video will use and scenario.yaml says how it was made
  if (a.fps > 0) overrides.push_back({"render.fps", std::to_string(static_cast<int>(a.fps))});
  if (!a.size.empty()) {
    int w = 0, h = 0;
    if (!parse_size(a.size, &w, &h)) {
      throw ScenarioError("--size " + a.size +
                          ": expected WIDTHxHEIGHT with both at least 1 pixel, e.g. 1280x720");
    }
    overrides.push_back({"render.width", std::to_string(w)});
    overrides.push_back({"render.height", std::to_string(h)});
  }
  if (!a.camera.empty()) overrides.push_back({"render.camera", a.camera});
  if (a.frames) overrides.push_back({"render.frames", "true"});
  const Scenario s = load_scenario(a.scenario, overrides);
  if (a.render && s.plant.type != PlantType::kMujoco) {
    throw ScenarioError(a.scenario + ": --render draws MuJoCo runs; plant.type is '" +
                        choice_name("plant.type", s.plant.type) + "' (expected 'mujoco')");
  }
  RunOptions opt;
  opt.out_dir = a.out.empty() ? default_output_directory(a.scenario, s.name) : a.out;
  opt.quiet = a.quiet;
  opt.progress_label = s.name;
  if (wall_clock_limit(s) > 0.0) {
    std::fprintf(stderr,
                 "auvdive run: note: controller.npc.max_time = %g s limits each solve by wall "
                 "time: log.csv depends on the machine's load and this run is marked not "
                 "reproducible (summary.json \"reproducible\": false); 0 removes the limit\n",
                 wall_clock_limit(s));
  }
  const RunOutcome r = execute_run(s, opt);
  if (!a.quiet) {
    const auto& m = r.metrics;
    std::printf("%s: %s\n", s.name.c_str(), r.status.c_str());
    std::printf(
        "  depth IAE %.3f m s, settling time %s, depth RMSE after %.0f s %.4f m\n", m.depth_iae,
        std::isfinite(m.settling_time) ? (std::to_string(m.settling_time) + " s").c_str() : "never",
        s.metrics.steady_start, m.depth_rmse_settled);
    std::printf(
        "  max |pitch| %.2f deg, max |bow| %.2f deg, max |stern| %.2f deg, "
        "constraint violations %d\n",
        m.max_abs_pitch * 180 / M_PI, m.max_abs_bow * 180 / M_PI, m.max_abs_stern * 180 / M_PI,
        m.constraint_violations);
    // a 6-DOF plant's roll, heading and rudder, when its log has them
    const auto logs = [&](const char* column) {
      return std::find(m.plant_columns.begin(), m.plant_columns.end(), column) !=
             m.plant_columns.end();
    };
    const auto deg = [](double rad) {
      char buf[32];
      std::snprintf(buf, sizeof buf, "%.2f deg", rad * 180 / M_PI);
      return std::isfinite(rad) ? std::string(buf) : std::string("n/a");
    };
    char after[48];
    std::snprintf(after, sizeof after, " after %.0f s ", s.metrics.steady_start);
    std::string lateral;
    if (logs("roll")) {
      lateral += "max |roll| " + deg(m.max_abs_roll) + ", roll RMS" + after + deg(m.roll_rms);
    }
    if (logs("heading_error")) {
      lateral +=
          (lateral.empty() ? "" : ", ") + std::string("heading RMSE") + after + deg(m.heading_rmse);
    }
    if (logs("rudder")) {
      lateral +=
          (lateral.empty() ? "" : ", ") + std::string("max |rudder| ") + deg(m.max_abs_rudder);
    }
    if (!lateral.empty()) std::printf("  %s\n", lateral.c_str());
    std::printf("  wrote %s\n", opt.out_dir.c_str());
  }
  if (r.status == kInterruptedStatus) {
    std::fprintf(stderr,
                 "auvdive run: %s: interrupted by signal %d at t = %.1f s (summary.json says "
                 "\"interrupted\"; the rows so far are in %s)\n",
                 a.scenario.c_str(), interrupt_signal(),
                 r.loop.rows.empty() ? 0.0 : r.loop.rows.back().t, opt.out_dir.c_str());
    return interrupt_exit_status();
  }
  int render_status = 0;
  if (a.render) {
    // a run that stopped early is rendered up to where it stopped
    render::RenderOptions ro;
    ro.quiet = a.quiet;
    render_status = render::render_run_directory(opt.out_dir, ro);
  }
  if (!r.ok) {
    std::fprintf(stderr,
                 "auvdive run: %s: the run stopped: %s (files up to that point are in %s)\n",
                 a.scenario.c_str(), r.status.c_str(), opt.out_dir.c_str());
    return 1;
  }
  return render_status;
}

void register_run(CLI::App& app, int* exit_code) {
  auto args = std::make_shared<RunArgs>();
  CLI::App* cmd = app.add_subcommand("run", "Run a scenario and write its run directory");
  cmd->add_option("scenario", args->scenario, "Scenario file (YAML)")->required();
  cmd->add_option("--out", args->out, "Run directory (default renders/<scenario name>)");
  add_set_option(cmd, &args->sets);
  cmd->add_flag("--render", args->render,
                "Also render video.mp4 and contact_sheet.png (MuJoCo runs; see `auvdive render`)");
  cmd->add_option("--fps", args->fps, "Frame rate of the trajectory and video (render.fps)")
      ->check(CLI::Range(1.0, 240.0));
  cmd->add_option("--size", args->size, "Frame size WIDTHxHEIGHT (render.width, render.height)");
  cmd->add_option("--camera", args->camera,
                  "profile | side | chase | below | above (render.camera)");
  cmd->add_flag("--frames", args->frames,
                "With --render, also write frames/frame_NNNNN.png (render.frames)");
  cmd->add_flag("--quiet,-q", args->quiet, "No progress bar and no summary on stdout");
  cmd->callback([args, exit_code] { *exit_code = run_command(*args); });
}

const CommandRegistrar kRun(10, register_run);

}  // namespace
}  // namespace auvdive::app
