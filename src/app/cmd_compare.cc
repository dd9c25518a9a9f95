// auvdive compare RUN_DIR RUN_DIR... [--out DIR] [--video [--size WxH] [--fps F] [--camera C]]
#include <cstdio>
#include <stdexcept>

#include "src/app/commands.h"
#include "src/render/compare_video.h"
#include "src/report/output_file.h"
#include "src/sim/compare.h"

namespace auvdive::app {
namespace {

void register_compare(CLI::App& app, int* exit_code) {
  struct Args {
    std::vector<std::string> dirs;
    std::string out = "renders/compare";
    bool video = false;
    std::string size = "640x360";
    double fps = 0;
    std::string camera;
    bool quiet = false;
  };
  auto a = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand(
      "compare", "Overlay finished runs (paper Fig. 4 and 5) and tabulate their metrics");
  cmd->add_option("runs", a->dirs, "Run directories")->required();
  cmd->add_option("--out", a->out, "Where the figures and metrics.md go (default renders/compare)");
  cmd->add_flag("--video", a->video,
                "Also render compare.mp4: 2 to 4 MuJoCo runs of one sea side by side or in a "
                "2x2 grid");
  cmd->add_option("--size", a->size, "With --video: the size of one panel (default 640x360)");
  cmd->add_option("--fps", a->fps, "With --video: frames per second (default the first run's)")
      ->check(CLI::Range(0.1, 240.0));
  cmd->add_option("--camera", a->camera, "With --video: profile, side, chase, below or above")
      ->check(CLI::IsMember({"profile", "side", "chase", "below", "above"}));
  cmd->add_flag("--quiet,-q", a->quiet, "With --video: no progress bar");
  cmd->callback([a, exit_code] {
    render::CompareVideoOptions vo;
    if (a->video) {
      if (a->dirs.size() < 2 || a->dirs.size() > 4) {
        std::fprintf(stderr, "auvdive compare: --video takes 2 to 4 run directories, got %zu\n",
                     a->dirs.size());
        *exit_code = 2;
        return;
      }
      if (!parse_size(a->size, &vo.panel_width, &vo.panel_height)) {
        std::fprintf(stderr, "auvdive compare: --size %s: expected WIDTHxHEIGHT, e.g. 640x360\n",
                     a->size.c_str());
        *exit_code = 2;
        return;
      }
      vo.fps = a->fps;
      vo.camera = a->camera;
      vo.quiet = a->quiet;
    }
    try {
      const CompareResult r = compare_runs(a->dirs, a->out);
      std::fputs(r.table.c_str(), stdout);
      for (const auto& f : r.files) std::printf("wrote %s\n", f.c_str());
      *exit_code = 0;
    } catch (const OutputError& e) {
      // a file that cannot be written is a run-time failure, not bad input
      std::fprintf(stderr, "auvdive compare: %s\n", e.what());
      *exit_code = 1;
    } catch (const std::runtime_error& e) {
      std::fprintf(stderr, "auvdive compare: %s\n", e.what());
      *exit_code = 2;
      return;
    }
    if (!a->video) return;
    try {
      const render::CompareVideoReport v = render::render_compare_video(a->dirs, a->out, vo);
      std::printf("wrote %s (%d panels, %dx%d, %d frames in %.1f s)\n", v.path.c_str(), v.panels,
                  v.width, v.height, v.frames, v.seconds);
    } catch (const std::invalid_argument& e) {
      std::fprintf(stderr, "auvdive compare: %s\n", e.what());
      *exit_code = 2;
    } catch (const std::exception& e) {
      std::fprintf(stderr, "auvdive compare: %s\n", e.what());
      *exit_code = 1;
    }
  });
}

const CommandRegistrar kCompare(60, register_compare);

}  // namespace
}  // namespace auvdive::app
