// render_run_directory: the files of a run directory to frames and video.
#include "src/render/render_run.h"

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
    waves = make_wave_field(s);  // the same seed gives the same sea
  } catch (const std::exception& e) {
    std::fprintf(stderr, "auvdive render: %s\n", e.what());
    return 2;
  }

  // the render: options or a model that does not match are bad input too
  RenderReport rep;
  try {
    rep = render_trajectory(s, tr, waves, run_dir, opt);
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "auvdive render: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "auvdive render: %s\n", e.what());
    return 1;
  }

  // the outcome; a missing encoder is said, not failed
  if (!rep.video_note.empty() && opt.make_video) {
    std::fprintf(stderr, "auvdive render: %s (the frames are in %s)\n", rep.video_note.c_str(),
                 rep.frames_dir.c_str());
  }
  if (!opt.quiet) {
    std::printf("rendered %d frames %dx%d at %g fps in %.1f s (%.1f frames/s): %s%s%s\n",
                rep.frames, rep.width, rep.height, rep.fps, rep.seconds,
                rep.seconds > 0 ? rep.frames / rep.seconds : 0.0, rep.frames_dir.c_str(),
                rep.video ? ", " : "", rep.video ? rep.video_path.c_str() : "");
  }
  return 0;
}

}  // namespace auvdive::render
