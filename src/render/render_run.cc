// render_run_directory: the files of a run directory to frames and video.
#include "src/render/render_run.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include "src/sim/ocean_setup.h"

namespace auvdive::render {

int render_run_directory(const std::string& run_dir, const RenderOptions& opt) {
  namespace fs = std::filesystem;
  const fs::path dir(run_dir);
  const std::string scenario_path = (dir / "scenario.yaml").string();
  const std::string trajectory_path = (dir / "trajectory.csv").string();

  // the inputs: a bad or missing file is bad input (2)
  Scenario s;
  Trajectory tr;
  LoggedRoll roll;  // a 6-DOF run's roll, for the HUD
  std::shared_ptr<const ocean::WaveField> waves;
  try {
    if (!fs::is_directory(dir)) throw std::invalid_argument(run_dir + ": not a run directory");
    if (!fs::exists(scenario_path)) {
      throw std::invalid_argument(scenario_path + ": missing (is " + run_dir +
                                  " a run directory?)");
    }
    if (!fs::exists(trajectory_path)) {
      throw std::invalid_argument(trajectory_path +
                                  ": missing (only MuJoCo runs record a trajectory; run with "
                                  "plant.type=mujoco)");
    }
    s = load_scenario(scenario_path);
    tr = read_trajectory(trajectory_path);
    roll = read_logged_roll((dir / "log.csv").string());
    waves = make_wave_field(s);  // the same seed gives the same sea
  } catch (const std::exception& e) {
    std::fprintf(stderr, "auvdive render: %s\n", e.what());
    return 2;
  }

  // the render: options or a model that does not match are bad input too
  RenderReport rep;
  try {
    rep = render_trajectory(s, tr, waves, run_dir, opt, roll);
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "auvdive render: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "auvdive render: %s\n", e.what());
    return 1;
  }

  // the outcome; a missing encoder is said, not failed
  if (!rep.video_note.empty() && opt.make_video) {
    std::fprintf(stderr, "auvdive render: %s%s%s%s\n", rep.video_note.c_str(),
                 rep.frames_dir.empty() ? "" : " (the frames are in ", rep.frames_dir.c_str(),
                 rep.frames_dir.empty() ? "" : ")");
  }
  if (!opt.quiet) {
    std::string wrote;
    for (const std::string* w : {&rep.video_path, &rep.contact_sheet, &rep.frames_dir}) {
      if (w->empty() || (w == &rep.video_path && !rep.video)) continue;
      wrote += (wrote.empty() ? "" : ", ") + *w;
    }
    std::printf("rendered %d frames %dx%d at %g fps in %.1f s (%.1f frames/s): %s\n", rep.frames,
                rep.width, rep.height, rep.fps, rep.seconds,
                rep.seconds > 0 ? rep.frames / rep.seconds : 0.0, wrote.c_str());
    const RenderStages& st = rep.stages;
    const double n = std::max(1, rep.frames);
    std::printf(
        "  per frame [ms]: sea %.1f, draw %.1f, read-back %.1f, waiting for the encoder %.1f, "
        "contact sheet %.1f\n",
        1e3 * st.sea / n, 1e3 * st.draw / n, 1e3 * st.read / n, 1e3 * st.wait / n,
        1e3 * st.sheet / n);
  }
  return 0;
}

}  // namespace auvdive::render
