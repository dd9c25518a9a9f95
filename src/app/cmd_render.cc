// auvdive render RUN_DIR [--fps F] [--size WxH] [--camera C] [--video | --no-video] [--quiet]
//
// Re-renders a MuJoCo run from its trajectory.csv without re-simulating:
// frames/frame_NNNNN.png and video.mp4 in the run directory.
#include <cstdio>
#include <regex>

#include "src/app/commands.h"
#include "src/render/render_run.h"

namespace auvdive::app {

// "1280x720" into width and height; false on anything else (a zero side too).
bool parse_size(const std::string& text, int* width, int* height) {
  static const std::regex kSize("([0-9]{1,5})[xX]([0-9]{1,5})");
  std::smatch m;
  if (!std::regex_match(text, m, kSize)) return false;
  *width = std::stoi(m[1]);
  *height = std::stoi(m[2]);
  return *width >= 1 && *height >= 1;  // 0 would silently mean the scenario's size
}

namespace {

struct RenderArgs {
  std::string run_dir;
  double fps = 0.0;
  std::string size;
  std::string camera;
  std::string model;
  std::string ffmpeg = "ffmpeg";
  bool video = true;
  bool quiet = false;
};

int render_command(const RenderArgs& a) {
  render::RenderOptions opt;
  opt.fps = a.fps;
  if (!a.size.empty() && !parse_size(a.size, &opt.width, &opt.height)) {
    std::fprintf(stderr,
                 "auvdive render: --size %s: expected WIDTHxHEIGHT with both at least 1 pixel, "
                 "e.g. 1280x720\n",
                 a.size.c_str());
    return 2;
  }
  opt.camera = a.camera;
  opt.model = a.model;
  opt.ffmpeg = a.ffmpeg;
  opt.make_video = a.video;
  opt.quiet = a.quiet;
  return render::render_run_directory(a.run_dir, opt);
}

void register_render(CLI::App& app, int* exit_code) {
  auto args = std::make_shared<RenderArgs>();
  CLI::App* cmd = app.add_subcommand(
      "render", "Render a MuJoCo run directory's trajectory.csv to frames/ and video.mp4");
  cmd->add_option("run_dir", args->run_dir, "Run directory (scenario.yaml, trajectory.csv)")
      ->required();
  cmd->add_option("--fps", args->fps,
                  "Frames per second (default: the scenario's render.fps; another rate "
                  "re-samples the trajectory)")
      ->check(CLI::Range(0.1, 240.0));
  cmd->add_option("--size", args->size, "Frame size WIDTHxHEIGHT (default: render.width x height)");
  cmd->add_option("--camera", args->camera,
                  "Camera: side, chase, below or above (default: render.camera)")
      ->check(CLI::IsMember({"side", "chase", "below", "above"}));
  cmd->add_option("--model", args->model, "MJCF to draw (default: the scenario's plant.model)");
  cmd->add_option("--ffmpeg", args->ffmpeg, "The ffmpeg program (a name in PATH or a path)");
  cmd->add_flag("--video,!--no-video", args->video, "Encode video.mp4 (default on)");
  cmd->add_flag("--quiet,-q", args->quiet, "No progress bar and no summary on stdout");
  cmd->callback([args, exit_code] { *exit_code = render_command(*args); });
}

const CommandRegistrar kRender(50, register_render);

}  // namespace
}  // namespace auvdive::app
