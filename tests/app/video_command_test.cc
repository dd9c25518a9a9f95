// End-to-end tests of the review videos: `auvdive compare --video` (panels
// side by side, one sea) and `auvdive sweep --render-worst` /
// `auvdive render-worst` (the runs with the largest criterion), on short,
// small MuJoCo runs.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "src/render/video_encoder.h"
#include "tests/app/cli_test.h"

namespace auvdive {
namespace {

namespace fs = std::filesystem;
using testing::read_file;
using testing::run_auvdive;
using testing::temp_dir;

std::string quoted(const fs::path& p) {
  return "'" + p.string() + "'";
}

// The main job's scenario, short and small.
const std::string kShort =
    "scenarios/dolphin_sea_state_3.yaml --quiet --set duration=1 --set waves.components=30 "
    "--set render.fps=10 --set render.width=96 --set render.height=64";

// width,height,frames of a video's first stream by ffprobe; "" without ffprobe.
std::string probe(const fs::path& video) {
  const char* path_env = std::getenv("PATH");
  const std::string ffprobe = render::find_program("ffprobe", path_env ? path_env : "");
  if (ffprobe.empty()) return "";
  std::string out;
  render::run_program(ffprobe,
                      {"-v", "error", "-count_frames", "-select_streams", "v:0", "-show_entries",
                       "stream=width,height,nb_read_frames", "-of", "csv=p=0", video.string()},
                      &out);
  out.erase(std::remove(out.begin(), out.end(), '\n'), out.end());
  return out;
}

TEST(CompareVideo, PanelsSideBySideTheWidthIsTheirSumAndOneSeaOnly) {
  const auto dir = temp_dir("compare-video");
  const auto a = dir / "pid", b = dir / "pcnmol", other = dir / "other_sea", out = dir / "cmp";
  ASSERT_EQ(run_auvdive("run " + kShort + " --set controller.type=pid --out " + quoted(a)).status,
            0);
  ASSERT_EQ(run_auvdive("run " + kShort + " --out " + quoted(b)).status, 0);
  const auto r = run_auvdive("compare " + quoted(a) + " " + quoted(b) +
                             " --video --quiet --size 96x64 --out " + quoted(out));
  ASSERT_EQ(r.status, 0) << r.output;
  ASSERT_TRUE(fs::exists(out / "compare.mp4")) << r.output;
  const std::string p = probe(out / "compare.mp4");
  if (p.empty()) GTEST_SKIP() << "no ffprobe";
  // two 96 x 64 panels side by side, 1 s x 10 fps
  EXPECT_EQ(p, "192,64,10");

  // three runs: a 2 x 2 grid
  const auto r3 = run_auvdive("compare " + quoted(a) + " " + quoted(b) + " " + quoted(a) +
                              " --video --quiet --size 96x64 --out " + quoted(out / "three"));
  ASSERT_EQ(r3.status, 0) << r3.output;
  EXPECT_EQ(probe(out / "three" / "compare.mp4"), "192,128,10");

  // another sea is refused, naming the runs
  ASSERT_EQ(run_auvdive("run " + kShort + " --set waves.seed=2 --out " + quoted(other)).status, 0);
  const auto bad = run_auvdive("compare " + quoted(a) + " " + quoted(other) +
                               " --video --quiet --size 96x64 --out " + quoted(out / "bad"));
  EXPECT_EQ(bad.status, 2) << bad.output;
  EXPECT_NE(bad.output.find("not in the same sea"), std::string::npos) << bad.output;
  fs::remove_all(dir);
}

// The metric of every record in runs.jsonl.
std::map<long, double> metric_by_index(const fs::path& runs, const std::string& key) {
  std::map<long, double> out;
  std::istringstream in(read_file(runs));
  for (std::string line; std::getline(in, line);) {
    const auto j = nlohmann::json::parse(line);
    out[j["index"].get<long>()] = j["metrics"][key].get<double>();
  }
  return out;
}

// The indices of the n largest values.
std::vector<long> largest(const std::map<long, double>& m, size_t n) {
  std::vector<std::pair<double, long>> v;
  for (const auto& [i, x] : m) v.push_back({x, i});
  std::sort(v.begin(), v.end(), [](auto& a, auto& b) { return a.first > b.first; });
  std::vector<long> out;
  for (size_t i = 0; i < n && i < v.size(); ++i) out.push_back(v[i].second);
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<long> rendered(const fs::path& worst) {
  std::vector<long> out;
  for (const auto& e : fs::directory_iterator(worst)) {
    if (e.is_directory()) out.push_back(std::stol(e.path().filename().string()));
  }
  std::sort(out.begin(), out.end());
  return out;
}

TEST(RenderWorst, RendersTheRunsWithTheLargestCriterion) {
  const auto dir = temp_dir("render-worst");
  const fs::path sweep = dir / "worst_sweep.yaml";
  std::ofstream(sweep) << "name: worst_sweep\n"
                       << "base: " << AUVDIVE_SOURCE_DIR << "/scenarios/dolphin_sea_state_3.yaml\n"
                       << "runs: 4\nseed: 5\nparameters:\n"
                       << "  duration: 1\n  controller.type: pid\n  waves.components: 30\n"
                       << "  render.fps: 10\n  render.width: 96\n  render.height: 64\n"
                       << "  perturb.mass: {uniform: {min: 0.9, max: 1.1}}\n";
  const auto out = dir / "out";
  const auto r = run_auvdive("sweep " + quoted(sweep) + " --quiet --jobs 1 --out " + quoted(out) +
                             " --render-worst 2 --by depth_iae");
  ASSERT_EQ(r.status, 0) << r.output;
  const auto iae = metric_by_index(out / "runs.jsonl", "depth_iae");
  ASSERT_EQ(iae.size(), 4u);
  EXPECT_EQ(rendered(out / "worst"), largest(iae, 2));
  for (long i : rendered(out / "worst")) {
    const fs::path run = out / "worst" / std::to_string(i);
    EXPECT_TRUE(fs::exists(run / "contact_sheet.png")) << run;
    EXPECT_TRUE(fs::exists(run / "video.mp4")) << run;
    EXPECT_FALSE(fs::exists(run / "frames")) << run;
    // the re-run is the sweep's run: the same metric
    const auto s = nlohmann::json::parse(read_file(run / "summary.json"));
    EXPECT_DOUBLE_EQ(s["depth_iae"].get<double>(), iae.at(i)) << run;
  }
  EXPECT_NE(read_file(out / "worst" / "worst.md").find("| depth_iae |"), std::string::npos);

  // on the finished directory, by another criterion
  fs::remove_all(out / "worst");
  const auto again = run_auvdive("render-worst " + quoted(out) + " 1 --by max_abs_pitch --quiet");
  ASSERT_EQ(again.status, 0) << again.output;
  EXPECT_EQ(rendered(out / "worst"),
            largest(metric_by_index(out / "runs.jsonl", "max_abs_pitch"), 1));

  // a metric no run has is bad input
  const auto bad = run_auvdive("render-worst " + quoted(out) + " 1 --by no_such_metric --quiet");
  EXPECT_EQ(bad.status, 2) << bad.output;
  EXPECT_NE(bad.output.find("no_such_metric"), std::string::npos) << bad.output;
  fs::remove_all(dir);
}

}  // namespace
}  // namespace auvdive
