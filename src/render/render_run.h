// Rendering a run: the frames of trajectory.csv as an H.264 video, a
// contact sheet and, when asked, PNG files, headless.
//
//   run_dir/video.mp4                    H.264, yuv420p, at the frame rate
//   run_dir/contact_sheet.png            9 frames at evenly spaced times with their HUD values
//   run_dir/frames/frame_00000.png ...   one PNG per frame (only when asked:
//                                        --frames or render.frames: true)
//
// The frames go to ffmpeg raw through a pipe as OpenGL reads them (bottom
// row first; ffmpeg flips them), encoded alongside the drawing. The sea
// drawn is the sea whose loads the vehicle felt: the run's wave field with
// its amplitudes times waves.load_scale (the MuJoCo plant scales the wave
// kinematics by it), and the HUD says so when the scale is not 1.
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
  double fps = 0.0;    // frames per second; 0: the scenario's render.fps
  int width = 0;       // frame size [px]; 0: the scenario's render.width
  int height = 0;      //                   0: the scenario's render.height
  std::string camera;  // profile | side | chase | below | above; "": the scenario's render.camera
  bool make_video = true;         // encode video.mp4
  int png_frames = -1;            // frames/*.png: 1 yes, 0 no, -1 the scenario's render.frames
  bool contact_sheet = true;      // contact_sheet.png
  bool quiet = false;             // no progress bar and no summary line
  std::string ffmpeg = "ffmpeg";  // the encoder program: a name looked up in PATH, or a path
  std::string model;              // MJCF to draw; "": the scenario's plant.model
  int png_compression = 1;        // zlib level of the frames (0-9)
  int png_threads = 1;            // threads compressing frames
  std::string video_preset = "superfast";  // x264 preset (speed over size: video_encoder.h)
  int video_crf = 20;                      // x264 quality
};

// Where the time of a render went [s of wall time on the drawing thread].
struct RenderStages {
  double sea = 0.0;    // the heightfield refilled and uploaded, the scene updated
  double draw = 0.0;   // mjr_render, the insets and the HUD
  double read = 0.0;   // glReadPixels
  double wait = 0.0;   // blocked on the encoder's or the PNG writers' queue
  double sheet = 0.0;  // the contact sheet
};

// What a render produced.
struct RenderReport {
  int frames = 0;
  int width = 0, height = 0;
  double fps = 0.0;
  std::string frames_dir;     // "" when no PNG frames were written
  bool video = false;         // video.mp4 written
  std::string contact_sheet;  // its path, "" when none
  std::string video_path;
  std::string video_note;  // why there is no video ("" when there is one)
  double seconds = 0.0;    // wall time of the whole render
  RenderStages stages;
};

// The frames to draw: their times, states and HUD series.
struct FrameSchedule {
  std::vector<double> t;
  std::vector<std::vector<double>> qpos;
  HudSeries hud;  // without the wave series (render_trajectory adds it)
  int frames() const { return static_cast<int>(t.size()); }
};

// Samples the trajectory at k / fps for k = 0, 1, ... while k / fps is
// before t_end and not after the last row (see the file comment). m gives
// the joint types (quaternions are re-normalized); its nq must match the
// trajectory's. Throws std::invalid_argument on fps <= 0, an empty
// trajectory or a mismatch of nq.
FrameSchedule schedule_frames(const Trajectory& tr, const mjModel* m, double fps, double t_end);

// The HUD's fixed labels for a scenario: controller, observer, sea state,
// and what waves.load_scale scaled when it is not 1.
HudLabels hud_labels(const Scenario& s);

// The sea the vehicle felt: `waves` with every amplitude times `scale`
// (the same field when scale is 1; calm when it is 0).
std::shared_ptr<const ocean::WaveField> felt_sea(std::shared_ptr<const ocean::WaveField> waves,
                                                 double scale);

// The roll a run logged (log.csv's `roll` column against its `t`; SNAME,
// rad), which the trajectory does not carry; empty without a roll column.
struct LoggedRoll {
  std::vector<double> t, roll;
  bool empty() const { return t.empty(); }
};
// Reads it from a run's log.csv: empty when the file is missing or has no
// roll column. Throws std::invalid_argument naming the file when it cannot
// be read as a table or its t or roll column holds a non-number.
LoggedRoll read_logged_roll(const std::string& log_csv);
// The roll at each of the times by linear interpolation between the logged
// samples (held at the ends); empty when `roll` is.
std::vector<double> roll_at(const LoggedRoll& roll, const std::vector<double>& times);

// Renders `tr` of scenario `s` with the sea `waves` (unscaled: the
// scenario's load scale is applied here) into out_dir (video.mp4,
// contact_sheet.png, frames/ when asked); the HUD shows `roll` when it is
// not empty. Throws std::invalid_argument for bad options or input
// and std::runtime_error when rendering or writing fails. A missing
// ffmpeg (or one without libx264) is not an error: the report says why
// there is no video.
RenderReport render_trajectory(const Scenario& s, const Trajectory& tr,
                               std::shared_ptr<const ocean::WaveField> waves,
                               const std::string& out_dir, const RenderOptions& opt,
                               const LoggedRoll& roll = {});

// Re-renders a run directory from its scenario.yaml and trajectory.csv,
// with the sea rebuilt from the scenario (the same seed gives the same
// sea) and the roll of its log.csv when the log has a roll column. Prints the outcome (and any
// error) and returns the exit status: 0 rendered (also when ffmpeg is missing: the contact sheet is
// written and a message says why there is no video), 2 bad input (no scenario.yaml or
// trajectory.csv, a bad file, bad options, a model that does not match),
// 1 rendering or encoding failed.
int render_run_directory(const std::string& run_dir, const RenderOptions& opt);

}  // namespace auvdive::render
