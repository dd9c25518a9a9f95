// A run directory rendered whole: duration x fps frames, a video that
// decodes to as many frames, re-sampling at another rate, no ffmpeg, bad
// input.
#include "src/render/render_run.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>

#include "src/render/png_writer.h"
#include "src/render/video_encoder.h"

namespace auvdive::render {
namespace {

namespace fs = std::filesystem;

const std::string kFixture = std::string(AUVDIVE_SOURCE_DIR) + "/tests/render/test_vehicle.xml";

// A run directory with a resolved-looking scenario and a trajectory of
// the fixture vehicle (nq = 5: surge, heave, pitch, bow, stern) recorded
// at `fps` from a loop stepping at 0.01 s.
fs::path make_run_dir(const std::string& name, double duration, int fps, int nq = 5) {
  const fs::path dir = fs::temp_directory_path() / "auvdive_render_tests" / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "scenario.yaml")
      << "name: render_test\n"
      << "duration: " << duration << "\n"
      << "plant:\n  type: mujoco\n  model: " << kFixture << "\n"
      << "controller:\n  type: pid\n"
      << "waves:\n  spectrum: pierson-moskowitz\n  significant_height: 0.88\n"
      << "  peak_period: 7.5\n  components: 30\n  seed: 7\n"
      << "render:\n  fps: " << fps << "\n  width: 160\n  height: 96\n";
  TrajectoryWriter w((dir / "trajectory.csv").string(), fps, nq);
  const double dt = 0.01;
  for (int i = 0; i * dt <= duration + 1e-9; ++i) {
    const double t = i * dt;
    std::vector<double> q(nq, 0.0);
    q[0] = 1.832 * t;
    if (nq > 1) q[1] = 0.3 * std::sin(t);
    if (nq > 2) q[2] = 0.05 * std::sin(2 * t);
    if (w.due(t)) w.write(t, q.data(), 3.5 - q[1], -q[2], 0.1, -0.1, 3.5, 0.0);
  }
  w.flush();
  return dir;
}

int count_frames(const fs::path& dir) {
  int n = 0;
  for (const auto& e : fs::directory_iterator(dir / "frames")) {
    if (e.path().extension() == ".png") ++n;
  }
  return n;
}

RenderOptions quiet_options() {
  RenderOptions opt;
  opt.quiet = true;
  return opt;
}

TEST(RenderRun, FramesAreDurationTimesFpsAndTheVideoDecodesToAsMany) {
  const fs::path dir = make_run_dir("video", 2.0, 10);
  ASSERT_EQ(render_run_directory(dir.string(), quiet_options()), 0);

  // 2 s x 10 fps
  EXPECT_EQ(count_frames(dir), 20);
  EXPECT_TRUE(fs::exists(dir / "frames" / "frame_00000.png"));
  EXPECT_TRUE(fs::exists(dir / "frames" / "frame_00019.png"));
  const RgbImage first = read_png((dir / "frames" / "frame_00000.png").string());
  EXPECT_EQ(first.width, 160);
  EXPECT_EQ(first.height, 96);

  // the video: H.264, yuv420p, 20 frames when decoded
  ASSERT_TRUE(fs::exists(dir / "video.mp4"));
  EXPECT_FALSE(fs::exists(dir / "video.mp4.log"));
  const char* path_env = std::getenv("PATH");
  const std::string ffprobe = find_program("ffprobe", path_env ? path_env : "");
  if (ffprobe.empty()) GTEST_SKIP() << "no ffprobe to decode the video";
  std::string out;
  ASSERT_EQ(run_program(ffprobe,
                        {"-v", "error", "-count_frames", "-select_streams", "v:0", "-show_entries",
                         "stream=codec_name,pix_fmt,nb_read_frames", "-of", "csv=p=0",
                         (dir / "video.mp4").string()},
                        &out),
            0);
  EXPECT_THAT(out, testing::HasSubstr("h264,"));
  EXPECT_THAT(out, testing::HasSubstr("yuv420p"));
  EXPECT_THAT(out, testing::HasSubstr(",20"));
}

TEST(RenderRun, AnotherRateResamplesAndClearsOldFrames) {
  const fs::path dir = make_run_dir("resample", 2.0, 10);
  RenderOptions opt = quiet_options();
  opt.make_video = false;
  opt.fps = 15;
  ASSERT_EQ(render_run_directory(dir.string(), opt), 0);
  EXPECT_EQ(count_frames(dir), 30);
  opt.fps = 5;
  ASSERT_EQ(render_run_directory(dir.string(), opt), 0);
  EXPECT_EQ(count_frames(dir), 10);  // frames 10..29 of the first render removed
}

TEST(RenderRun, WithoutFfmpegFramesAndAClearMessageAndStatusZero) {
  const fs::path dir = make_run_dir("no_ffmpeg", 1.0, 10);
  RenderOptions opt = quiet_options();
  opt.ffmpeg = "/nonexistent/bin/ffmpeg";
  testing::internal::CaptureStderr();
  const int status = render_run_directory(dir.string(), opt);
  const std::string err = testing::internal::GetCapturedStderr();
  EXPECT_EQ(status, 0);
  EXPECT_EQ(count_frames(dir), 10);
  EXPECT_FALSE(fs::exists(dir / "video.mp4"));
  EXPECT_THAT(err, testing::HasSubstr("no video.mp4"));
  EXPECT_THAT(err, testing::HasSubstr("/nonexistent/bin/ffmpeg"));
  EXPECT_THAT(err, testing::HasSubstr("not found"));
}

TEST(RenderRun, BadInputIsStatusTwoWithTheReason) {
  struct Case {
    std::string what;
    std::function<fs::path()> make;
    std::string expected;
  };
  const Case cases[] = {
      {"not a directory", [] { return fs::path("/nonexistent/run"); }, "not a run directory"},
      {"no trajectory",
       [] {
         const fs::path d = make_run_dir("no_trajectory", 1.0, 10);
         fs::remove(d / "trajectory.csv");
         return d;
       },
       "trajectory.csv: missing"},
      {"qpos of another model", [] { return make_run_dir("wrong_nq", 1.0, 10, 3); },
       "3 qpos columns but the model has nq = 5"},
      {"bad scenario",
       [] {
         const fs::path d = make_run_dir("bad_scenario", 1.0, 10);
         std::ofstream(d / "scenario.yaml") << "duration: -1\n";
         return d;
       },
       "duration"},
  };
  for (const Case& c : cases) {
    const fs::path dir = c.make();
    testing::internal::CaptureStderr();
    const int status = render_run_directory(dir.string(), quiet_options());
    const std::string err = testing::internal::GetCapturedStderr();
    EXPECT_EQ(status, 2) << c.what;
    EXPECT_THAT(err, testing::HasSubstr(c.expected)) << c.what;
  }
  // a bad camera name is bad input too
  const fs::path dir = make_run_dir("bad_camera", 1.0, 10);
  RenderOptions opt = quiet_options();
  opt.camera = "top";
  testing::internal::CaptureStderr();
  EXPECT_EQ(render_run_directory(dir.string(), opt), 2);
  EXPECT_THAT(testing::internal::GetCapturedStderr(), testing::HasSubstr("unknown camera 'top'"));
}

TEST(ScheduleFrames, InterpolatesBetweenRowsAndStopsAtTheEnd) {
  mjModel* m = mj_loadXML(kFixture.c_str(), nullptr, nullptr, 0);
  ASSERT_NE(m, nullptr);
  Trajectory tr;
  for (int i = 0; i <= 4; ++i) {
    const double t = 0.5 * i;
    tr.t.push_back(t);
    tr.qpos.push_back({2.0 * t, -t, 0.0, 0.1, 0.2});
    tr.depth.push_back(t);
    tr.pitch.push_back(0.0);
    tr.bow.push_back(0.1);
    tr.stern.push_back(0.2);
    tr.depth_ref.push_back(3.5);
    tr.pitch_ref.push_back(0.0);
  }
  // rows every 0.5 s to t = 2; frames at 0.25 s steps before t = 2
  const FrameSchedule f = schedule_frames(tr, m, 4.0, 2.0);
  ASSERT_EQ(f.frames(), 8);
  EXPECT_DOUBLE_EQ(f.t[3], 0.75);
  EXPECT_NEAR(f.qpos[3][0], 1.5, 1e-12);
  EXPECT_NEAR(f.qpos[3][1], -0.75, 1e-12);
  EXPECT_NEAR(f.hud.depth[3], 0.75, 1e-12);
  // a run that stopped at t = 2 of a 10 s scenario: frames up to t = 2
  EXPECT_EQ(schedule_frames(tr, m, 4.0, 10.0).frames(), 9);
  EXPECT_THROW(schedule_frames(tr, m, 0.0, 2.0), std::invalid_argument);
  tr.qpos[0].pop_back();
  for (auto& q : tr.qpos) q.resize(4);
  EXPECT_THROW(schedule_frames(tr, m, 4.0, 2.0), std::invalid_argument);
  mj_deleteModel(m);
}

TEST(FindProgram, LooksInPathOrTakesAPath) {
  EXPECT_EQ(find_program("sh", "/nonexistent:/bin"), "/bin/sh");
  EXPECT_EQ(find_program("sh", "/nonexistent"), "");
  EXPECT_EQ(find_program("/bin/sh", ""), "/bin/sh");
  EXPECT_EQ(find_program("/nonexistent/sh", "/bin"), "");
  EXPECT_EQ(find_program("", "/bin"), "");
}

TEST(PngWriter, RoundTrip) {
  RgbImage img;
  img.width = 7;
  img.height = 5;
  for (int i = 0; i < 7 * 5 * 3; ++i) img.rgb.push_back(static_cast<unsigned char>(i * 37));
  const std::string path = (fs::temp_directory_path() / "auvdive_render_tests" / "rt.png").string();
  fs::create_directories(fs::path(path).parent_path());
  for (int level : {0, 1, 9}) {
    write_png(path, img, level);
    const RgbImage back = read_png(path);
    EXPECT_EQ(back.width, 7);
    EXPECT_EQ(back.height, 5);
    EXPECT_EQ(back.rgb, img.rgb);
  }
  EXPECT_THROW(write_png("/nonexistent/dir/x.png", img), std::runtime_error);
  EXPECT_THROW(read_png("/nonexistent/x.png"), std::runtime_error);
}

}  // namespace
}  // namespace auvdive::render
