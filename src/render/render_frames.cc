// The frame pipeline: sample the trajectory, draw each frame, hand it to
// the PNG writers and to ffmpeg, which work alongside the drawing.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <stdexcept>

#include "controllers/dive_model/units.h"
#include "src/render/contact_sheet.h"
#include "src/render/frame_renderer.h"
#include "src/render/png_writer.h"
#include "src/render/render_run.h"
#include "src/render/video_encoder.h"
#include "src/sim/csv_table.h"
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
  HudLabels l{choice_name("controller.type", s.controller.type),
              choice_name("observer.type", s.observer.type), sea_label(s.waves), ""};
  if (s.waves.load_scale != 1.0 && s.waves.sea.spectrum != ocean::SpectrumType::kNone) {
    char buf[160];
    std::snprintf(buf, sizeof(buf), "drawn and felt x%.3g (waves.load_scale)", s.waves.load_scale);
    l.note = buf;
  }
  return l;
}

std::shared_ptr<const ocean::WaveField> felt_sea(std::shared_ptr<const ocean::WaveField> waves,
                                                 double scale) {
  if (!waves || waves->is_calm() || scale == 1.0) return waves;
  if (scale == 0.0) return ocean::WaveField::calm();
  std::vector<ocean::WaveComponent> c = waves->components();
  for (ocean::WaveComponent& w : c) w.amplitude *= scale;
  return std::make_shared<const ocean::WaveField>(waves->spec(), std::move(c));
}

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// Frame buffers handed to the encoder and the writers, reused once they
// are done with them.
class FramePool {
 public:
  FramePool(int width, int height) : width_(width), height_(height) {}
  std::shared_ptr<RgbImage> take() {
    for (auto& f : frames_) {
      if (f.use_count() == 1) return f;
    }
    auto f = std::make_shared<RgbImage>();
    f->width = width_;
    f->height = height_;
    f->bottom_up = true;
    f->rgb.resize(static_cast<size_t>(width_) * height_ * 3);
    frames_.push_back(f);
    return f;
  }

 private:
  int width_, height_;
  std::vector<std::shared_ptr<RgbImage>> frames_;
};

// The encoder for out_dir/video.mp4, or null with *note saying why not.
std::unique_ptr<VideoEncoder> open_video(const RenderOptions& opt, const std::string& out_dir,
                                         int width, int height, double fps, std::string* path,
                                         std::string* note) {
  if (!opt.make_video) {
    *note = "no video.mp4: not asked for";
    return nullptr;
  }
  const char* path_env = std::getenv("PATH");
  const std::string ffmpeg = find_program(opt.ffmpeg, path_env ? path_env : "");
  if (ffmpeg.empty()) {
    *note = "no video.mp4: ffmpeg ('" + opt.ffmpeg + "') was not found" +
            (opt.ffmpeg.find('/') == std::string::npos ? " in PATH" : "") +
            "; install ffmpeg (scripts/setup) and run `auvdive render` again";
    return nullptr;
  }
  if (!ffmpeg_has_libx264(ffmpeg)) {
    *note = "no video.mp4: " + ffmpeg + " has no libx264 (H.264) encoder";
    return nullptr;
  }
  VideoSettings vs;
  vs.ffmpeg_path = ffmpeg;
  vs.output = (fs::path(out_dir) / "video.mp4").string();
  vs.width = width;
  vs.height = height;
  vs.fps = fps;
  vs.preset = opt.video_preset;
  vs.crf = opt.video_crf;
  vs.bottom_up = true;
  *path = vs.output;
  return std::make_unique<VideoEncoder>(vs);
}

}  // namespace

LoggedRoll read_logged_roll(const std::string& log_csv) {
  LoggedRoll out;
  std::error_code ec;
  if (!fs::is_regular_file(log_csv, ec)) return out;
  // the header alone decides: a log without roll is not read further (an
  // older or damaged log does not stop a render that does not need it)
  {
    std::ifstream in(log_csv);
    std::string header;
    std::getline(in, header);
    std::stringstream names(header);
    bool has_roll = false;
    for (std::string name; std::getline(names, name, ',');) has_roll = has_roll || name == "roll";
    if (!has_roll) return out;
  }
  CsvTable log;
  try {
    log = read_csv(log_csv);
  } catch (const std::exception& e) {
    throw std::invalid_argument(e.what());
  }
  if (!log.has("roll")) return out;
  if (!log.has("t")) throw std::invalid_argument(log_csv + ": a roll column but no t column");
  for (const char* c : {"t", "roll"}) {
    const std::vector<double>& v = log.at(c);
    for (size_t i = 0; i < v.size(); ++i) {
      if (!std::isfinite(v[i])) {
        throw std::invalid_argument(log_csv + ": row " + std::to_string(i + 2) + ": " + c +
                                    ": not a number");
      }
    }
  }
  out.t = log.at("t");
  out.roll = log.at("roll");
  return out;
}

std::vector<double> roll_at(const LoggedRoll& roll, const std::vector<double>& times) {
  std::vector<double> out;
  if (roll.empty()) return out;
  out.reserve(times.size());
  const int n = static_cast<int>(roll.t.size());
  int i = 0;
  for (double tk : times) {
    // bracketing samples i, j with t[i] <= tk < t[j] (times ascending)
    while (i + 1 < n && roll.t[i + 1] <= tk) ++i;
    const int j = std::min(i + 1, n - 1);
    double a = 0.0;
    if (j != i && tk > roll.t[i]) a = (tk - roll.t[i]) / (roll.t[j] - roll.t[i]);
    out.push_back(lerp(roll.roll, i, j, std::clamp(a, 0.0, 1.0)));
  }
  return out;
}

RenderReport render_trajectory(const Scenario& s, const Trajectory& tr,
                               std::shared_ptr<const ocean::WaveField> waves,
                               const std::string& out_dir, const RenderOptions& opt,
                               const LoggedRoll& roll) {
  const auto start = Clock::now();

  // options over the scenario's render settings
  RenderReport rep;
  rep.fps = opt.fps > 0 ? opt.fps : s.render.fps;
  rep.width = opt.width > 0 ? opt.width : s.render.width;
  rep.height = opt.height > 0 ? opt.height : s.render.height;
  FrameStyle style;
  style.width = rep.width;
  style.height = rep.height;
  style.camera = choose_camera(opt.camera, s.render.camera, "render");
  if (opt.png_compression < 0 || opt.png_compression > 9) {
    throw std::invalid_argument("render: PNG compression must be 0..9");
  }
  const bool png_frames = opt.png_frames < 0 ? s.render.frames : opt.png_frames > 0;
  if (!waves) waves = ocean::WaveField::calm();
  // the sea the vehicle felt
  waves = felt_sea(std::move(waves), s.waves.load_scale);

  // the frames to draw, the wave above the hull and the profile's framing
  const std::string model_path = opt.model.empty() ? s.model_path() : opt.model;
  FrameSchedule schedule;
  {
    RenderModel probe_model(model_path, SeaPatchSpec{60, 35, 2, 2, 1.0}, 16, 16);
    schedule = schedule_frames(tr, probe_model.model(), rep.fps, s.duration);
    schedule.hud.roll = roll_at(roll, schedule.t);
    double z_min = 0.0, ref_max = 0.0;
    const int hull = probe_model.parts().hull_body;
    for (int k = 0; k < schedule.frames(); ++k) {
      probe_model.set_qpos(schedule.qpos[k].data());
      const double* x = probe_model.data()->xpos + 3 * hull;
      schedule.hud.wave.push_back(waves->elevation(schedule.t[k], x[0], -x[1]));
      z_min = std::min(z_min, x[2]);
      ref_max = std::max(ref_max, schedule.hud.depth_ref[k]);
    }
    profile_framing(z_min, ref_max, elevation_bound(*waves), &style);
  }
  FrameRenderer renderer(model_path, waves, style);
  rep.frames = schedule.frames();
  Hud hud(hud_labels(s), schedule.hud);

  // outputs: frames/ (when asked) emptied of older frames, the video
  // encoder if ffmpeg is there, the contact sheet
  const fs::path frames_dir = fs::path(out_dir) / "frames";
  if (png_frames) {
    fs::create_directories(frames_dir);
    clear_old_frames(frames_dir);
    rep.frames_dir = frames_dir.string();
  } else if (fs::is_directory(frames_dir)) {
    clear_old_frames(frames_dir);  // frames of an older render would not match this one
    std::error_code ec;
    fs::remove(frames_dir, ec);  // only if empty
  }
  std::unique_ptr<VideoEncoder> video =
      open_video(opt, out_dir, rep.width, rep.height, rep.fps, &rep.video_path, &rep.video_note);
  std::unique_ptr<PngWriterPool> pngs;
  if (png_frames) {
    pngs = std::make_unique<PngWriterPool>(opt.png_threads, 2 * std::max(1, opt.png_threads) + 2,
                                           opt.png_compression);
  }
  std::unique_ptr<ContactSheet> sheet;
  if (opt.contact_sheet) sheet = std::make_unique<ContactSheet>(rep.frames, rep.width, rep.height);
  FramePool pool(rep.width, rep.height);

  // draw, read back, hand on
  ProgressBar bar("render", rep.frames, opt.quiet);
  for (int k = 0; k < rep.frames; ++k) {
    auto t0 = Clock::now();
    renderer.draw(schedule.t[k], schedule.qpos[k].data(), schedule.hud.depth_ref[k], &hud, k);
    rep.stages.draw += seconds_since(t0);
    t0 = Clock::now();
    std::shared_ptr<RgbImage> image = pool.take();
    renderer.read_rgb_bottom_up(image->rgb.data());
    rep.stages.read += seconds_since(t0);
    if (sheet && sheet->wants(k)) {
      t0 = Clock::now();
      sheet->add(k, *image, hud.caption(k));
      rep.stages.sheet += seconds_since(t0);
    }
    t0 = Clock::now();
    std::shared_ptr<const RgbImage> shared = image;
    if (pngs) pngs->push((frames_dir / frame_name(k)).string(), shared);
    const bool fed = !video || video->push(shared);
    rep.stages.wait += seconds_since(t0);
    if (!fed) break;
    bar.update(k + 1, std::to_string(k + 1) + "/" + std::to_string(rep.frames) + " frames");
  }
  rep.stages.sea = renderer.sea_seconds();
  rep.stages.draw -= rep.stages.sea;

  // the contact sheet, then wait for the writers and the encoder
  if (sheet) {
    const auto t0 = Clock::now();
    rep.contact_sheet = (fs::path(out_dir) / "contact_sheet.png").string();
    sheet->write(renderer, rep.contact_sheet);
    rep.stages.sheet += seconds_since(t0);
  }
  if (pngs) pngs->finish();
  if (video) {
    const std::string failure = video->finish();
    if (!failure.empty()) throw std::runtime_error("video encoding failed: " + failure);
    rep.video = true;
  }
  bar.finish(std::to_string(rep.frames) + " frames");
  rep.seconds = seconds_since(start);
  return rep;
}

}  // namespace auvdive::render
