// compare.mp4: two to four runs of the same sea in one video, time-
// synchronized, side by side (two runs) or in a 2 x 2 grid (three or four;
// a fourth panel stays dark for three), each panel drawn with its own HUD
// and labelled with its controller and its key metrics from summary.json.
//
// Every panel is rendered by a renderer of its own at the panel's size;
// the panels are tiled in memory into one frame and piped to ffmpeg. Frame
// k of every panel shows time k / fps; a run that stopped early holds its
// last frame. All panels share the profile view's framing (the deepest
// hull and reference of all runs), so depths compare across panels.
#pragma once

#include <string>
#include <vector>

namespace auvdive::render {

struct CompareVideoOptions {
  int panel_width = 640;  // [px]
  int panel_height = 360;
  double fps = 0.0;    // 0: the first run's render.fps
  std::string camera;  // "": the first run's render.camera
  std::string ffmpeg = "ffmpeg";
  std::string preset = "superfast";
  bool quiet = false;  // no progress bar
};

struct CompareVideoReport {
  std::string path;  // out_dir/compare.mp4
  int frames = 0;
  int width = 0, height = 0;  // of the whole frame
  int panels = 0;
  double seconds = 0.0;
};

// The key metrics line of a run's summary.json (depth RMSE settled, IAE,
// max |pitch|, status). Throws std::runtime_error naming the file when it
// is missing or not JSON.
std::string panel_metrics(const std::string& run_dir);

// Renders the run directories (2 to 4, each with scenario.yaml,
// trajectory.csv and summary.json) into out_dir/compare.mp4. Throws
// std::invalid_argument for bad input (a count outside 2..4, a missing or
// bad file, runs whose seas differ: the wave components the vehicles felt)
// and std::runtime_error when ffmpeg is missing or encoding fails.
CompareVideoReport render_compare_video(const std::vector<std::string>& run_dirs,
                                        const std::string& out_dir, const CompareVideoOptions& opt);

}  // namespace auvdive::render
