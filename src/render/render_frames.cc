// The frame pipeline: sample the trajectory, draw each frame, hand it to
// the PNG writers and to ffmpeg, which work alongside the drawing.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <regex>
#include <stdexcept>

#include "controllers/dive_model/units.h"
#include "src/render/frame_renderer.h"
#include "src/render/png_writer.h"
#include "src/render/render_run.h"
#include "src/render/video_encoder.h"
#include "src/sim/progress.h"

namespace auvdive::render {
namespace {

namespace fs = std::filesystem;

// Linear interpolation of a between rows i and i+1 at fraction a.
double lerp(const std::vector<double>& v, int i, int j, double a) {
  return v[i] + a * (v[j] - v[i]);
}

// Normalizes the quaternions of free and ball joints in qpos.
void normalize_quaternions(const mjModel* m, double* qpos) {
  for (int j = 0; j < m->njnt; ++j) {
    const int adr = m->jnt_qposadr[j];
    if (m->jnt_type[j] == mjJNT_FREE) mju_normalize4(qpos + adr + 3);
    if (m->jnt_type[j] == mjJNT_BALL) mju_normalize4(qpos + adr);
  }
}

std::string sea_label(const ScenarioWaves& w) {
  const ocean::SeaSpec& sea = w.sea;
  if (sea.spectrum == ocean::SpectrumType::kNone) return "calm";
  const char* name = sea.spectrum == ocean::SpectrumType::kJonswap ? "JONSWAP" : "PM";
  const char* period = sea.convention == ocean::PeriodConvention::kMean           ? "T1"
                       : sea.convention == ocean::PeriodConvention::kZeroCrossing ? "Tz"
                                                                                  : "T0";
  char buf[160];
  std::snprintf(buf, sizeof(buf), "%s Hs %.2f m %s %.1f s, %.0f deg", name, sea.significant_height,
                period, sea.period, sea.heading * kRadToDeg);
  return buf;
}

// Removes frame_NNNNN.png files left by an earlier render.
void clear_old_frames(const fs::path& dir) {
  static const std::regex kFrame("frame_[0-9]{5,}\\.png");
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    if (std::regex_match(e.path().filename().string(), kFrame)) fs::remove(e.path(), ec);
  }
}

std::string frame_name(int k) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "frame_%05d.png", k);
  return buf;
}

}  // namespace

FrameSchedule schedule_frames(const Trajectory& tr, const mjModel* m, double fps, double t_end) {
  if (!(fps > 0.0) || !std::isfinite(fps)) throw std::invalid_argument("render: fps must be > 0");
  if (tr.rows() == 0) throw std::invalid_argument("render: the trajectory has no rows");
  if (tr.nq() != m->nq) {
    throw std::invalid_argument("render: the trajectory has " + std::to_string(tr.nq()) +
                                " qpos columns but the model has nq = " + std::to_string(m->nq));
  }
  // frame times k / fps before t_end and not after the last row
  constexpr double kSlack = 1e-6;
  const double last = std::min(t_end - kSlack, tr.t.back() + kSlack);
  FrameSchedule f;
  const int n_rows = tr.rows();
  int i = 0;
  for (long k = 0;; ++k) {
    const double tk = static_cast<double>(k) / fps;
    if (tk > last || (k > 0 && tk >= t_end - kSlack)) break;
    // bracketing rows i, j with t[i] <= tk < t[j] (clamped at the ends)
    while (i + 1 < n_rows && tr.t[i + 1] <= tk) ++i;
    const int j = std::min(i + 1, n_rows - 1);
    double a = 0.0;
    if (j != i && tk > tr.t[i]) a = (tk - tr.t[i]) / (tr.t[j] - tr.t[i]);
    a = std::clamp(a, 0.0, 1.0);

    std::vector<double> q(m->nq);
    for (int c = 0; c < m->nq; ++c) q[c] = tr.qpos[i][c] + a * (tr.qpos[j][c] - tr.qpos[i][c]);
    normalize_quaternions(m, q.data());
    f.t.push_back(tk);
    f.qpos.push_back(std::move(q));
    f.hud.t.push_back(tk);
    f.hud.depth.push_back(lerp(tr.depth, i, j, a));
    f.hud.pitch.push_back(lerp(tr.pitch, i, j, a));
    f.hud.bow.push_back(lerp(tr.bow, i, j, a));
    f.hud.stern.push_back(lerp(tr.stern, i, j, a));
    f.hud.depth_ref.push_back(lerp(tr.depth_ref, i, j, a));
    f.hud.pitch_ref.push_back(lerp(tr.pitch_ref, i, j, a));
  }
  return f;
}

HudLabels hud_labels(const Scenario& s) {
  return HudLabels{choice_name("controller.type", s.controller.type),
                   choice_name("observer.type", s.observer.type), sea_label(s.waves)};
}

RenderReport render_trajectory(const Scenario& s, const Trajectory& tr,
                               std::shared_ptr<const ocean::WaveField> waves,
                               const std::string& out_dir, const RenderOptions& opt) {
  const auto start = std::chrono::steady_clock::now();

  // options over the scenario's render settings
  RenderReport rep;
  rep.fps = opt.fps > 0 ? opt.fps : s.render.fps;
  rep.width = opt.width > 0 ? opt.width : s.render.width;
  rep.height = opt.height > 0 ? opt.height : s.render.height;
  FrameStyle style;
  style.width = rep.width;
  style.height = rep.height;
  const std::string camera =
      opt.camera.empty() ? choice_name("render.camera", s.render.camera) : opt.camera;
  if (!parse_camera_view(camera, &style.camera)) {
    throw std::invalid_argument("render: unknown camera '" + camera +
                                "' (expected side, chase, below or above)");
  }
  if (opt.png_compression < 0 || opt.png_compression > 9) {
    throw std::invalid_argument("render: PNG compression must be 0..9");
  }
  if (!waves) waves = ocean::WaveField::calm();

  // the renderer (model, sea, context) and the frames to draw
  const std::string model_path = opt.model.empty() ? s.model_path() : opt.model;
  FrameRenderer renderer(model_path, waves, style);
  const FrameSchedule schedule = schedule_frames(tr, renderer.model().model(), rep.fps, s.duration);
  rep.frames = schedule.frames();
  Hud hud(hud_labels(s), schedule.hud);

  // outputs: frames/ emptied of older frames, the video encoder if ffmpeg is there
  const fs::path frames_dir = fs::path(out_dir) / "frames";
  fs::create_directories(frames_dir);
  clear_old_frames(frames_dir);
  rep.frames_dir = frames_dir.string();
  std::unique_ptr<VideoEncoder> video;
  if (opt.make_video) {
    const char* path_env = std::getenv("PATH");
    const std::string ffmpeg = find_program(opt.ffmpeg, path_env ? path_env : "");
    if (ffmpeg.empty()) {
      rep.video_note = "no video.mp4: ffmpeg ('" + opt.ffmpeg + "') was not found" +
                       (opt.ffmpeg.find('/') == std::string::npos ? " in PATH" : "") +
                       "; install ffmpeg (scripts/setup) and run `auvdive render` again";
    } else if (!ffmpeg_has_libx264(ffmpeg)) {
      rep.video_note = "no video.mp4: " + ffmpeg + " has no libx264 (H.264) encoder";
    } else {
      VideoSettings vs;
      vs.ffmpeg_path = ffmpeg;
      vs.output = (fs::path(out_dir) / "video.mp4").string();
      vs.width = rep.width;
      vs.height = rep.height;
      vs.fps = rep.fps;
      vs.preset = opt.video_preset;
      video = std::make_unique<VideoEncoder>(vs);
      rep.video_path = vs.output;
    }
  } else {
    rep.video_note = "no video.mp4: not asked for";
  }
  PngWriterPool pngs(opt.png_threads, 2 * std::max(1, opt.png_threads) + 2, opt.png_compression);

  // draw, read back, hand on
  ProgressBar bar("render", rep.frames, opt.quiet);
  for (int k = 0; k < rep.frames; ++k) {
    renderer.draw(schedule.t[k], schedule.qpos[k].data(), schedule.hud.depth_ref[k], &hud, k);
    auto image = std::make_shared<RgbImage>();
    image->width = rep.width;
    image->height = rep.height;
    image->rgb.resize(static_cast<size_t>(rep.width) * rep.height * 3);
    renderer.read_rgb(image->rgb.data());
    std::shared_ptr<const RgbImage> shared = image;
    pngs.push((frames_dir / frame_name(k)).string(), shared);
    if (video && !video->push(shared)) break;
    bar.update(k + 1, std::to_string(k + 1) + "/" + std::to_string(rep.frames) + " frames");
  }

  // wait for the writers and the encoder
  pngs.finish();
  if (video) {
    const std::string failure = video->finish();
    if (!failure.empty()) throw std::runtime_error("video encoding failed: " + failure);
    rep.video = true;
  }
  bar.finish(std::to_string(rep.frames) + " frames");
  rep.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return rep;
}

}  // namespace auvdive::render
