// auvdive render RUN_DIR [--fps F] [--size WxH] [--camera C] [--video | --no-video] [--frames]
//                       [--quiet]
//
// Re-renders a MuJoCo run from its trajectory.csv without re-simulating:
// video.mp4, contact_sheet.png and (with --frames) frames/frame_NNNNN.png
// in the run directory.
#include <cstdio>
#include <regex>

#include "src/app/commands.h"
#include "src/render/render_run.h"
#include "src/sim/trajectory.h"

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
  bool frames = false;
  bool quiet = false;
  std::string preset;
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
  if (a.frames) opt.png_frames = 1;
  if (!a.preset.empty()) opt.video_preset = a.preset;
  opt.quiet = a.quiet;
  // a trajectory left by another run is not drawn as this scenario's
  try {
    check_trajectory_scenario(a.run_dir + "/trajectory.csv", a.run_dir + "/scenario.yaml");
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "auvdive render: %s\n", e.what());
    return 2;
  }
  return render::render_run_directory(a.run_dir, opt);
}

void register_render(CLI::App& app, int* exit_code) {
  auto args = std::make_shared<RenderArgs>();
  CLI::App* cmd = app.add_subcommand(
      "render",
      "Render a MuJoCo run directory's trajectory.csv to video.mp4 and contact_sheet.png");
  cmd->add_option("run_dir", args->run_dir, "Run directory (scenario.yaml, trajectory.csv)")
      ->required();
  cmd->add_option("--fps", args->fps,
                  "Frames per second (default: the scenario's render.fps; another rate "
                  "re-samples the trajectory)")
      ->check(CLI::Range(0.1, 240.0));
  cmd->add_option("--size", args->size, "Frame size WIDTHxHEIGHT (default: render.width x height)");
  cmd->add_option("--camera", args->camera,
                  "Camera: profile, side, chase, below or above (default: render.camera)")
      ->check(CLI::IsMember({"profile", "side", "chase", "below", "above"}));
  cmd->add_option("--model", args->model, "MJCF to draw (default: the scenario's plant.model)");
  cmd->add_option("--ffmpeg", args->ffmpeg, "The ffmpeg program (a name in PATH or a path)");
  cmd->add_flag("--video,!--no-video", args->video, "Encode video.mp4 (default on)");
  cmd->add_flag("--frames", args->frames,
                "Also write every frame to frames/frame_NNNNN.png (default: render.frames)");
  cmd->add_option("--preset", args->preset, "x264 preset (default superfast)")
      ->check(CLI::IsMember({"ultrafast", "superfast", "veryfast", "faster", "fast", "medium"}));
  cmd->add_flag("--quiet,-q", args->quiet, "No progress bar and no summary on stdout");
  cmd->callback([args, exit_code] { *exit_code = render_command(*args); });
}

const CommandRegistrar kRender(50, register_render);

}  // namespace
}  // namespace auvdive::app
