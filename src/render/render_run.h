// Rendering a run: the frames of trajectory.csv as PNG files and an H.264
// video, headless.
//
//   run_dir/frames/frame_00000.png ...   one PNG per frame
//   run_dir/video.mp4                    H.264, yuv420p, at the frame rate
//
// Frame k shows the time k / fps, from 0 while k / fps is before the end
// of the run (the scenario's duration, or the last trajectory row if the
// run stopped early): duration x fps frames. The state of a frame is
// interpolated between the trajectory rows around its time (linearly;
// quaternions of free and ball joints normalized), so a rate other than
// the recorded one re-samples the run.
#pragma once

#include <mujoco/mujoco.h>

#include <memory>
#include <string>
#include <vector>

#include "src/ocean/wave_field.h"
#include "src/render/hud.h"
#include "src/sim/scenario.h"
#include "src/sim/trajectory.h"

namespace auvdive::render {

struct RenderOptions {
  double fps = 0.0;               // frames per second; 0: the scenario's render.fps
  int width = 0;                  // frame size [px]; 0: the scenario's render.width
  int height = 0;                 //                   0: the scenario's render.height
  std::string camera;             // side | chase | below | above; "": the scenario's render.camera
  bool make_video = true;         // also encode video.mp4
  bool quiet = false;             // no progress bar and no summary line
  std::string ffmpeg = "ffmpeg";  // the encoder program: a name looked up in PATH, or a path
  std::string model;              // MJCF to draw; "": the scenario's plant.model
  int png_compression = 1;        // zlib level of the frames (0-9)
  int png_threads = 1;            // threads compressing frames
  std::string video_preset = "veryfast";  // x264 preset
};

// What a render produced.
struct RenderReport {
  int frames = 0;
  int width = 0, height = 0;
  double fps = 0.0;
  std::string frames_dir;
  bool video = false;  // video.mp4 written
  std::string video_path;
  std::string video_note;  // why there is no video ("" when there is one)
  double seconds = 0.0;    // wall time of the whole render
};

// The frames to draw: their times, states and HUD series.
struct FrameSchedule {
  std::vector<double> t;
  std::vector<std::vector<double>> qpos;
  HudSeries hud;
  int frames() const { return static_cast<int>(t.size()); }
};

// Samples the trajectory at k / fps for k = 0, 1, ... while k / fps is
// before t_end and not after the last row (see the file comment). m gives
// the joint types (quaternions are re-normalized); its nq must match the
// trajectory's. Throws std::invalid_argument on fps <= 0, an empty
// trajectory or a mismatch of nq.
FrameSchedule schedule_frames(const Trajectory& tr, const mjModel* m, double fps, double t_end);

// The HUD's fixed labels for a scenario: controller, observer, sea state.
HudLabels hud_labels(const Scenario& s);

// Renders `tr` of scenario `s` with the sea `waves` into out_dir (frames/
// and video.mp4). Throws std::invalid_argument for bad options or input
// and std::runtime_error when rendering or writing fails. A missing
// ffmpeg (or one without libx264) is not an error: the report says why
// there is no video.
RenderReport render_trajectory(const Scenario& s, const Trajectory& tr,
                               std::shared_ptr<const ocean::WaveField> waves,
                               const std::string& out_dir, const RenderOptions& opt);

// Re-renders a run directory from its scenario.yaml and trajectory.csv,
// with the sea rebuilt from the scenario (the same seed gives the same
// sea). Prints the outcome (and any error) and returns the exit status:
// 0 rendered (also when ffmpeg is missing: the frames are written and a
// message says why there is no video), 2 bad input (no scenario.yaml or
// trajectory.csv, a bad file, bad options, a model that does not match),
// 1 rendering or encoding failed.
int render_run_directory(const std::string& run_dir, const RenderOptions& opt);

}  // namespace auvdive::render
