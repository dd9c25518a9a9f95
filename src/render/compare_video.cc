#include "src/render/compare_video.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "controllers/dive_model/units.h"
#include "src/render/frame_renderer.h"
#include "src/render/render_run.h"
#include "src/render/video_encoder.h"
#include "src/sim/ocean_setup.h"
#include "src/sim/progress.h"

namespace auvdive::render {
namespace {

namespace fs = std::filesystem;

struct Panel {
  std::string dir;
  Scenario scenario;
  Trajectory trajectory;
  std::shared_ptr<const ocean::WaveField> sea;  // as felt
  FrameSchedule schedule;
  std::unique_ptr<FrameRenderer> renderer;
  std::unique_ptr<Hud> hud;
};

std::string metric(const nlohmann::json& j, const char* key, double scale, const char* fmt) {
  if (!j.contains(key) || !j[key].is_number()) return "n/a";
  char buf[64];
  std::snprintf(buf, sizeof(buf), fmt, j[key].get<double>() * scale);
  return buf;
}

// Whether two seas are the same realization.
bool same_sea(const ocean::WaveField& a, const ocean::WaveField& b) {
  if (a.components().size() != b.components().size()) return false;
  if (!a.is_calm() && a.spec().heading != b.spec().heading) return false;
  for (size_t i = 0; i < a.components().size(); ++i) {
    const ocean::WaveComponent &x = a.components()[i], &y = b.components()[i];
    if (x.omega != y.omega || x.amplitude != y.amplitude || x.phase != y.phase || x.k != y.k) {
      return false;
    }
  }
  return true;
}

}  // namespace

std::string panel_metrics(const std::string& run_dir) {
  const fs::path path = fs::path(run_dir) / "summary.json";
  std::ifstream in(path);
  if (!in)
    throw std::runtime_error(path.string() + ": missing (is " + run_dir + " a run directory?)");
  nlohmann::json j;
  try {
    in >> j;
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(path.string() + ": " + e.what());
  }
  return "RMSE " + metric(j, "depth_rmse_settled", 1.0, "%.3f") + " m, IAE " +
         metric(j, "depth_iae", 1.0, "%.2f") + " m s, max|pitch| " +
         metric(j, "max_abs_pitch", kRadToDeg, "%.1f") + " deg, " +
         j.value("status", std::string("?"));
}

CompareVideoReport render_compare_video(const std::vector<std::string>& run_dirs,
                                        const std::string& out_dir,
                                        const CompareVideoOptions& opt) {
  const auto start = std::chrono::steady_clock::now();
  const int n = static_cast<int>(run_dirs.size());
  if (n < 2 || n > 4) {
    throw std::invalid_argument("compare --video: 2 to 4 run directories, got " +
                                std::to_string(n));
  }
  if (opt.panel_width < 16 || opt.panel_height < 16) {
    throw std::invalid_argument("compare --video: panels of at least 16 x 16 pixels");
  }

  // the runs: their files, their seas (which must be one sea)
  std::vector<Panel> panels(n);
  for (int i = 0; i < n; ++i) {
    Panel& p = panels[i];
    p.dir = run_dirs[i];
    const fs::path dir(p.dir);
    try {
      if (!fs::exists(dir / "trajectory.csv")) {
        throw std::invalid_argument((dir / "trajectory.csv").string() +
                                    ": missing (only MuJoCo runs record a trajectory)");
      }
      p.scenario = load_scenario((dir / "scenario.yaml").string());
      p.trajectory = read_trajectory((dir / "trajectory.csv").string());
      p.sea = felt_sea(make_wave_field(p.scenario), p.scenario.waves.load_scale);
    } catch (const std::invalid_argument&) {
      throw;
    } catch (const std::exception& e) {
      throw std::invalid_argument(e.what());
    }
    if (!same_sea(*p.sea, *panels[0].sea)) {
      throw std::invalid_argument("compare --video: " + p.dir + " and " + panels[0].dir +
                                  " are not in the same sea (waves.* differ); compare runs of "
                                  "one sea");
    }
  }
  const Scenario& first = panels[0].scenario;
  const double fps = opt.fps > 0 ? opt.fps : first.render.fps;
  FrameStyle style;
  style.width = opt.panel_width;
  style.height = opt.panel_height;
  style.camera = choose_camera(opt.camera, first.render.camera, "compare --video");

  // the schedules, and one framing for all panels
  double z_min = 0.0, ref_max = 0.0;
  int frames = 0;
  for (Panel& p : panels) {
    RenderModel probe(p.scenario.model_path(), SeaPatchSpec{60, 35, 2, 2, 1.0}, 16, 16);
    p.schedule = schedule_frames(p.trajectory, probe.model(), fps, p.scenario.duration);
    const int hull = probe.parts().hull_body;
    for (int k = 0; k < p.schedule.frames(); ++k) {
      probe.set_qpos(p.schedule.qpos[k].data());
      const double* x = probe.data()->xpos + 3 * hull;
      p.schedule.hud.wave.push_back(p.sea->elevation(p.schedule.t[k], x[0], -x[1]));
      z_min = std::min(z_min, x[2]);
      ref_max = std::max(ref_max, p.schedule.hud.depth_ref[k]);
    }
    frames = std::max(frames, p.schedule.frames());
  }
  profile_framing(z_min, ref_max, elevation_bound(*panels[0].sea), &style);
  for (Panel& p : panels) {
    p.renderer = std::make_unique<FrameRenderer>(p.scenario.model_path(), p.sea, style);
    HudLabels labels = hud_labels(p.scenario);
    labels.note = (labels.note.empty() ? "" : labels.note + "\n") + panel_metrics(p.dir);
    p.hud = std::make_unique<Hud>(labels, p.schedule.hud);
  }

  // the encoder for the tiled frame
  const int columns = 2, rows = n == 2 ? 1 : 2;
  CompareVideoReport rep;
  rep.panels = n;
  rep.frames = frames;
  rep.width = columns * opt.panel_width;
  rep.height = rows * opt.panel_height;
  const char* path_env = std::getenv("PATH");
  const std::string ffmpeg = find_program(opt.ffmpeg, path_env ? path_env : "");
  if (ffmpeg.empty()) {
    throw std::runtime_error("compare --video: ffmpeg ('" + opt.ffmpeg +
                             "') was not found; install ffmpeg (scripts/setup)");
  }
  fs::create_directories(out_dir);
  VideoSettings vs;
  vs.ffmpeg_path = ffmpeg;
  vs.output = (fs::path(out_dir) / "compare.mp4").string();
  vs.width = rep.width;
  vs.height = rep.height;
  vs.fps = fps;
  vs.preset = opt.preset;
  vs.bottom_up = true;
  rep.path = vs.output;
  VideoEncoder video(vs);

  // draw every panel, tile (bottom-up rows: the top row of panels last)
  std::vector<unsigned char> panel(static_cast<size_t>(opt.panel_width) * opt.panel_height * 3);
  ProgressBar bar("compare video", frames, opt.quiet);
  for (int k = 0; k < frames; ++k) {
    auto image = std::make_shared<RgbImage>();
    image->width = rep.width;
    image->height = rep.height;
    image->bottom_up = true;
    image->rgb.assign(static_cast<size_t>(rep.width) * rep.height * 3, 0);
    for (int i = 0; i < n; ++i) {
      Panel& p = panels[i];
      const int j = std::min(k, p.schedule.frames() - 1);  // a run that stopped holds its end
      p.renderer->draw(p.schedule.t[j], p.schedule.qpos[j].data(), p.schedule.hud.depth_ref[j],
                       p.hud.get(), j);
      p.renderer->read_rgb_bottom_up(panel.data());
      const int col = i % columns, row = i / columns;
      const int bottom = (rows - 1 - row) * opt.panel_height;
      const size_t line = static_cast<size_t>(opt.panel_width) * 3;
      for (int y = 0; y < opt.panel_height; ++y) {
        std::copy(panel.data() + y * line, panel.data() + (y + 1) * line,
                  image->rgb.data() +
                      (static_cast<size_t>(bottom + y) * rep.width + col * opt.panel_width) * 3);
      }
    }
    if (!video.push(image)) break;
    bar.update(k + 1, std::to_string(k + 1) + "/" + std::to_string(frames) + " frames");
  }
  const std::string failure = video.finish();
  if (!failure.empty()) throw std::runtime_error("compare --video: encoding failed: " + failure);
  bar.finish(std::to_string(frames) + " frames");
  rep.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return rep;
}

}  // namespace auvdive::render
