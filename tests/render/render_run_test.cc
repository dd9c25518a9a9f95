// A run directory rendered whole: duration x fps frames, a video that
// decodes to as many frames, no PNG frames unless asked, a contact sheet,
// re-sampling at another rate, no ffmpeg, bad input; the profile view's
// surface line and hull where the camera's projection puts them.
#include "src/render/render_run.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>

#include "src/render/contact_sheet.h"
#include "src/render/frame_renderer.h"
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

// The number of frames ffprobe decodes from a video, -1 without ffprobe.
int decoded_frames(const fs::path& video, std::string* codec = nullptr) {
  const char* path_env = std::getenv("PATH");
  const std::string ffprobe = find_program("ffprobe", path_env ? path_env : "");
  if (ffprobe.empty()) return -1;
  std::string out;
  if (run_program(ffprobe,
                  {"-v", "error", "-count_frames", "-select_streams", "v:0", "-show_entries",
                   "stream=codec_name,pix_fmt,nb_read_frames", "-of", "csv=p=0", video.string()},
                  &out) != 0) {
    return -2;
  }
  if (codec) *codec = out;
  const size_t comma = out.find_last_of(',');
  return comma == std::string::npos ? -3 : std::atoi(out.c_str() + comma + 1);
}

TEST(RenderRun, TheVideoHasDurationTimesFpsFramesAndNoPngFramesUnlessAsked) {
  const fs::path dir = make_run_dir("video", 2.0, 10);
  // a frames/ directory of an older render with PNG frames goes away
  fs::create_directories(dir / "frames");
  std::ofstream(dir / "frames" / "frame_00000.png") << "old";
  ASSERT_EQ(render_run_directory(dir.string(), quiet_options()), 0);
  EXPECT_FALSE(fs::exists(dir / "frames"));

  // the video: H.264, yuv420p, 2 s x 10 fps = 20 frames when decoded
  ASSERT_TRUE(fs::exists(dir / "video.mp4"));
  EXPECT_FALSE(fs::exists(dir / "video.mp4.log"));
  std::string codec;
  const int n = decoded_frames(dir / "video.mp4", &codec);
  if (n == -1) GTEST_SKIP() << "no ffprobe to decode the video";
  EXPECT_EQ(n, 20);
  EXPECT_THAT(codec, testing::HasSubstr("h264,"));
  EXPECT_THAT(codec, testing::HasSubstr("yuv420p"));

  // the contact sheet: 3 x 3 tiles of a third of the frame
  const RgbImage sheet = read_png((dir / "contact_sheet.png").string());
  EXPECT_EQ(sheet.width, 3 * (160 / 3));
  EXPECT_EQ(sheet.height, 3 * (96 / 3));
}

TEST(RenderRun, PngFramesWhenAskedAreDurationTimesFps) {
  const fs::path dir = make_run_dir("png_frames", 2.0, 10);
  RenderOptions opt = quiet_options();
  opt.png_frames = 1;
  ASSERT_EQ(render_run_directory(dir.string(), opt), 0);
  EXPECT_EQ(count_frames(dir), 20);
  const RgbImage first = read_png((dir / "frames" / "frame_00000.png").string());
  EXPECT_EQ(first.width, 160);
  EXPECT_EQ(first.height, 96);
  // the video agrees on the frame count
  const int n = decoded_frames(dir / "video.mp4");
  if (n != -1) {
    EXPECT_EQ(n, 20);
  }

  // and render.frames: true asks for them too
  const fs::path dir2 = make_run_dir("png_frames_key", 1.0, 10);
  std::ofstream(dir2 / "scenario.yaml", std::ios::app) << "  frames: true\n";
  ASSERT_EQ(render_run_directory(dir2.string(), quiet_options()), 0);
  EXPECT_EQ(count_frames(dir2), 10);
}

TEST(RenderRun, AnotherRateResamplesAndClearsOldFrames) {
  const fs::path dir = make_run_dir("resample", 2.0, 10);
  RenderOptions opt = quiet_options();
  opt.make_video = false;
  opt.png_frames = 1;
  opt.fps = 15;
  ASSERT_EQ(render_run_directory(dir.string(), opt), 0);
  EXPECT_EQ(count_frames(dir), 30);
  opt.fps = 5;
  ASSERT_EQ(render_run_directory(dir.string(), opt), 0);
  EXPECT_EQ(count_frames(dir), 10);  // frames 10..29 of the first render removed
}

TEST(RenderRun, WithoutFfmpegAContactSheetAClearMessageAndStatusZero) {
  const fs::path dir = make_run_dir("no_ffmpeg", 1.0, 10);
  RenderOptions opt = quiet_options();
  opt.ffmpeg = "/nonexistent/bin/ffmpeg";
  testing::internal::CaptureStderr();
  const int status = render_run_directory(dir.string(), opt);
  const std::string err = testing::internal::GetCapturedStderr();
  EXPECT_EQ(status, 0);
  EXPECT_FALSE(fs::exists(dir / "frames"));
  EXPECT_TRUE(fs::exists(dir / "contact_sheet.png"));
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

// Pixel (column, row) of a top-down image.
const unsigned char* pixel(const RgbImage& img, double column, double row) {
  const int c = std::clamp(static_cast<int>(std::lround(column)), 0, img.width - 1);
  const int r = std::clamp(static_cast<int>(std::lround(row)), 0, img.height - 1);
  return img.rgb.data() + (static_cast<size_t>(r) * img.width + c) * 3;
}

TEST(ProfileView, SurfaceLineHullAndReferenceAppearWhereTheProjectionPutsThem) {
  // a regular following sea (no change across the course), the hull at
  // 3.5 m, a camera framing 0.4 m crests down to 4.9 m
  const auto waves = ocean::WaveField::regular(0.4, 2.5, 0.0);  // 9.9 m long
  FrameStyle st;
  st.width = 320;
  st.height = 180;
  st.fin_insets = false;  // they cover part of the sky
  profile_framing(-3.5, 3.5, elevation_bound(*waves), &st);
  FrameRenderer r(kFixture, waves, st);
  const std::vector<double> q = {0.0, 0.0, 0.0, 0.2, -0.2};
  const double t = 1.3;
  r.draw(t, q.data(), 3.5);
  RgbImage img;
  img.width = st.width;
  img.height = st.height;
  img.rgb.resize(static_cast<size_t>(st.width) * st.height * 3);
  r.read_rgb(img.rgb.data());
  write_png((fs::temp_directory_path() / "auvdive_render_tests" / "profile.png").string(), img);

  // the hull's centre: the fixture's yellow (0.95 0.75 0.1), lit
  double col = 0, row = 0;
  const double hull[3] = {0.0, 0.0, -3.5};
  ASSERT_TRUE(r.project(hull, &col, &row));
  ASSERT_GT(col, 0);
  ASSERT_LT(col, st.width);
  const unsigned char* h = pixel(img, col, row);
  EXPECT_GT(h[0], 150) << "hull pixel " << int(h[0]) << " " << int(h[1]) << " " << int(h[2]);
  EXPECT_GT(h[1], 100);
  EXPECT_LT(h[2], 80);

  // the surface line (white) over the track, at the elevation of the sea
  // there; light sky above it and dark water below, where the mast and
  // the hull are not
  for (double x : {-4.0, -2.0, 2.0, 4.0}) {
    const double eta = waves->elevation(t, x, 0.0);
    const double p[3] = {x, r.profile_plane_y(), eta};
    ASSERT_TRUE(r.project(p, &col, &row));
    int whitest = 0;
    for (int dr = -2; dr <= 2; ++dr) {
      const unsigned char* s = pixel(img, col, row + dr);
      whitest = std::max(whitest, int(std::min({s[0], s[1], s[2]})));
    }
    EXPECT_GT(whitest, 215) << "no surface line at x " << x << " (column " << col << ", row " << row
                            << ")";
    const unsigned char* sky = pixel(img, col, row - 8);
    const unsigned char* water = pixel(img, col, row + 8);
    EXPECT_GT(sky[2], 180) << "x " << x;
    EXPECT_GT(sky[0] + sky[1] + sky[2], water[0] + water[1] + water[2] + 200) << "x " << x;
    EXPECT_GT(water[2], water[0] + 40) << "x " << x;  // water is blue, not grey
  }
  // the surface line is where the waves are: a crest's row above a trough's
  double crest_row = 0, trough_row = 0;
  double best_hi = -1, best_lo = 1;
  for (double x = -4; x <= 4; x += 0.25) {
    const double eta = waves->elevation(t, x, 0.0);
    const double p[3] = {x, r.profile_plane_y(), eta};
    double c = 0, rr = 0;
    r.project(p, &c, &rr);
    if (eta > best_hi) best_hi = eta, crest_row = rr;
    if (eta < best_lo) best_lo = eta, trough_row = rr;
  }
  EXPECT_LT(crest_row, trough_row - 5);

  // the reference depth: orange (1.0 0.4 0.1) beside the hull
  const double ref[3] = {3.6, r.profile_plane_y(), -3.5};
  ASSERT_TRUE(r.project(ref, &col, &row));
  int orange = 0;
  for (int dr = -2; dr <= 2; ++dr) {
    const unsigned char* s = pixel(img, col, row + dr);
    if (s[0] > 200 && s[1] > 60 && s[1] < 170 && s[2] < 90) ++orange;
  }
  EXPECT_GT(orange, 0) << "no reference line at column " << col << ", row " << row;
}

TEST(ContactSheet, EvenlySpacedFramesAndAveragedTiles) {
  EXPECT_EQ(contact_sheet_frames(100, 12),
            (std::vector<int>{0, 9, 18, 27, 36, 45, 54, 63, 72, 81, 90, 99}));
  EXPECT_EQ(contact_sheet_frames(3, 12), (std::vector<int>{0, 1, 2}));
  EXPECT_TRUE(contact_sheet_frames(0, 12).empty());
  // a 4 x 2 image of two colours halves averages to them per tile
  RgbImage img;
  img.width = 4;
  img.height = 2;
  for (int r = 0; r < 2; ++r) {
    for (int c = 0; c < 4; ++c) {
      const unsigned char v = c < 2 ? 10 : 200;
      img.rgb.insert(img.rgb.end(), {v, static_cast<unsigned char>(r * 100), 7});
    }
  }
  const RgbImage half = downscale(img, 2, 1);
  EXPECT_EQ(half.rgb, (std::vector<unsigned char>{10, 50, 7, 200, 50, 7}));
  EXPECT_THROW(downscale(img, 8, 1), std::invalid_argument);
}

TEST(FeltSea, TheDrawnSeaIsScaledByTheLoadScale) {
  auto waves = std::make_shared<const ocean::WaveField>(ocean::SeaSpec{});
  const auto half = felt_sea(waves, 0.5);
  for (double t : {0.0, 3.0, 7.7}) {
    EXPECT_NEAR(half->elevation(t, 2.0, 1.0), 0.5 * waves->elevation(t, 2.0, 1.0), 1e-12);
  }
  EXPECT_EQ(felt_sea(waves, 1.0), waves);
  EXPECT_TRUE(felt_sea(waves, 0.0)->is_calm());
  // the HUD says what was scaled
  Scenario s;
  s.waves.sea.spectrum = ocean::SpectrumType::kPiersonMoskowitz;
  EXPECT_EQ(hud_labels(s).note, "");
  s.waves.load_scale = 0.5;
  EXPECT_THAT(hud_labels(s).note, testing::HasSubstr("x0.5 (waves.load_scale)"));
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
  // a bottom-up image is written top row first
  RgbImage flipped = img;
  flipped.bottom_up = true;
  for (int r = 0; r < 5; ++r) {
    std::copy(img.rgb.begin() + (4 - r) * 21, img.rgb.begin() + (5 - r) * 21,
              flipped.rgb.begin() + r * 21);
  }
  write_png(path, flipped, 1);
  EXPECT_EQ(read_png(path).rgb, img.rgb);
  EXPECT_THROW(write_png("/nonexistent/dir/x.png", img), std::runtime_error);
  EXPECT_THROW(read_png("/nonexistent/x.png"), std::runtime_error);
}

}  // namespace
}  // namespace auvdive::render

namespace auvdive::render {
namespace {

// Writes dir/log.csv with t every 0.1 s to `duration` and, when with_roll,
// a roll column roll(t) among the others.
void write_log(const fs::path& dir, double duration, bool with_roll,
               const std::function<double(double)>& roll) {
  std::ofstream out(dir / "log.csv");
  out << "t,depth,qp_status" << (with_roll ? ",roll" : "") << ",yaw\n";
  for (int i = 0; i * 0.1 <= duration + 1e-9; ++i) {
    const double t = i * 0.1;
    char buf[128];
    std::snprintf(buf, sizeof buf, "%.10g,3.5,optimal", t);
    out << buf;
    if (with_roll) {
      std::snprintf(buf, sizeof buf, ",%.17g", roll(t));
      out << buf;
    }
    out << ",0.1\n";
  }
}

HudSeries two_frames() {
  HudSeries s;
  s.t = {0.0, 1.0};
  s.depth = {3.5, 3.6};
  s.pitch = {0.0, 0.02};
  s.bow = {0.0, 0.1};
  s.stern = {0.0, -0.1};
  s.depth_ref = {3.5, 3.5};
  s.pitch_ref = {0.0, 0.0};
  return s;
}

// The caption of a run without roll is as before; with a roll series it
// adds the roll in degrees (0.1 rad = 5.7 deg) after the pitch.
TEST(HudRoll, TheCaptionShowsRollOnlyWithARollSeries) {
  const Hud plain({}, two_frames());
  EXPECT_EQ(plain.caption(1), "t 1.0 s  depth 3.60 m  pitch +1.1 deg\nbow +5.7  stern -5.7 deg");
  HudSeries s = two_frames();
  s.roll = {0.0, -0.1};
  const Hud rolled({}, s);
  EXPECT_EQ(rolled.caption(1),
            "t 1.0 s  depth 3.60 m  pitch +1.1 deg  roll -5.7 deg\nbow +5.7  stern -5.7 deg");
  s.roll = {0.0};
  EXPECT_THROW(Hud({}, s), std::invalid_argument);
}

// roll = 0.02 t is linear, so interpolation between the 0.1 s samples is
// exact at any time; outside the log the end values hold.
TEST(RollFromLog, ReadAndSampledAtTheFrameTimes) {
  const fs::path dir = fs::temp_directory_path() / "auvdive_render_tests" / "roll_log";
  fs::remove_all(dir);
  fs::create_directories(dir);
  write_log(dir, 10.0, true, [](double t) { return 0.02 * t; });
  const LoggedRoll roll = read_logged_roll((dir / "log.csv").string());
  ASSERT_EQ(roll.t.size(), 101u);
  const std::vector<double> at = roll_at(roll, {-1.0, 0.0, 0.05, 3.333, 9.99, 10.0, 12.0});
  const std::vector<double> expect = {0.0, 0.0, 0.001, 0.06666, 0.1998, 0.2, 0.2};
  ASSERT_EQ(at.size(), expect.size());
  for (size_t i = 0; i < at.size(); ++i) EXPECT_NEAR(at[i], expect[i], 1e-12) << i;

  // no roll column, or no log: nothing, even when the rest is damaged
  write_log(dir, 1.0, false, nullptr);
  std::ofstream(dir / "log.csv", std::ios::app) << "1.1,3.5\n";  // a ragged row
  EXPECT_TRUE(read_logged_roll((dir / "log.csv").string()).empty());
  EXPECT_TRUE(read_logged_roll((dir / "none.csv").string()).empty());
  EXPECT_TRUE(roll_at(LoggedRoll{}, {0.0, 1.0}).empty());

  // a roll that is not a number is bad input naming the file and row
  std::ofstream(dir / "log.csv") << "t,roll\n0,0.1\n0.1,abc\n";
  try {
    read_logged_roll((dir / "log.csv").string());
    ADD_FAILURE() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), testing::HasSubstr("log.csv: row 3: roll: not a number"));
  }
}

RgbImage frame_png(const fs::path& dir, int k) {
  char name[32];
  std::snprintf(name, sizeof name, "frame_%05d.png", k);
  return read_png((dir / "frames" / name).string());
}

// The same run rendered without log.csv, with a log without roll, and with
// a log whose roll is 4 deg sin(t): the first two give the same frames
// byte for byte, the third adds the roll to the HUD (its text and panel),
// so its frames differ; and not in the band between the text box (the
// left 46 % at this size) and the panels (the right 28 %), where the
// vehicle and the sea are.
TEST(RenderRun, TheHudShowsRollOnlyWhenTheLogHasARollColumn) {
  RenderOptions opt = quiet_options();
  opt.make_video = false;
  opt.contact_sheet = false;
  opt.png_frames = 1;
  opt.width = 480;
  opt.height = 270;
  const fs::path none = make_run_dir("roll_none", 1.0, 5);
  const fs::path plain = make_run_dir("roll_plain", 1.0, 5);
  const fs::path rolled = make_run_dir("roll_rolled", 1.0, 5);
  write_log(plain, 1.0, false, nullptr);
  write_log(rolled, 1.0, true, [](double t) { return 4.0 * M_PI / 180 * std::sin(t); });
  for (const fs::path& d : {none, plain, rolled}) {
    ASSERT_EQ(render_run_directory(d.string(), opt), 0) << d;
  }
  for (int k : {0, 4}) {
    const RgbImage a = frame_png(none, k), b = frame_png(plain, k), c = frame_png(rolled, k);
    EXPECT_EQ(a.rgb, b.rgb) << "frame " << k;
    ASSERT_EQ(a.rgb.size(), c.rgb.size());
    EXPECT_NE(a.rgb, c.rgb) << "frame " << k;
    int middle = 0;
    for (int y = 0; y < a.height; ++y) {
      for (int x = a.width / 2; x < a.width * 70 / 100; ++x) {
        const size_t i = 3 * (static_cast<size_t>(y) * a.width + x);
        middle +=
            a.rgb[i] != c.rgb[i] || a.rgb[i + 1] != c.rgb[i + 1] || a.rgb[i + 2] != c.rgb[i + 2];
      }
    }
    EXPECT_EQ(middle, 0) << "frame " << k;
  }
}

}  // namespace
}  // namespace auvdive::render
