// The pinned reference runs: the SHA-256 of log.csv of each must stay the
// same through refactors. A change that alters one of them on purpose
// updates its hash here and says why in the commit and the note.
//
// Pinned on the code before the loop redesign (issue 13):
//   paper_depth_keeping.yaml as it is, with the PID, with the Taylor
//   linearization, with quasi-LPV and FOSO; paper_observers.yaml; and the
//   MuJoCo main job dolphin_sea_state_3.yaml.
// The main job's pin changed on purpose with issue 15 (vertical plane):
// added mass scaled to the wetted hull, the wave surge force and its log
// column wave_surge_force, M'q calibrated with the mast's damping, the
// hull's mass made exactly neutral (2902.67723 kg, was 2902.68). The wave
// surge force is then made a key, plant.wave_surge_force, off by default
// (it tripled the depth RMSE): the pin is the default run's, without it.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "tests/app/cli_test.h"

namespace auvdive {
namespace {

using testing::run_auvdive;
using testing::temp_dir;

// sha256sum of a file (coreutils), the 64 hex digits only.
std::string sha256_of(const std::filesystem::path& file) {
  const std::string cmd = "sha256sum '" + file.string() + "'";
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return "";
  char buf[128] = "";
  const size_t n = fread(buf, 1, 64, p);
  pclose(p);
  return std::string(buf, n);
}

struct Pinned {
  const char* name;
  const char* args;  // scenario and --set overrides
  const char* sha256;
};

class ReferenceLogs : public ::testing::TestWithParam<Pinned> {};

TEST_P(ReferenceLogs, LogCsvKeepsItsBytes) {
  const Pinned& p = GetParam();
  const auto dir = temp_dir(std::string("pinned-") + p.name);
  const auto r =
      run_auvdive(std::string("run ") + p.args + " --quiet --out '" + dir.string() + "'");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(sha256_of(dir / "log.csv"), p.sha256) << p.name << ": log.csv changed";
  std::filesystem::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(
    Pinned, ReferenceLogs,
    ::testing::Values(
        Pinned{"paper_pc_nmol", "scenarios/paper_depth_keeping.yaml",
               "c300f75401cb156c70a2b24e2e74c5a9170663e0f10dd7a6c411d1a2b7c45be0"},
        Pinned{"paper_pid", "scenarios/paper_depth_keeping.yaml --set controller.type=pid",
               "4bc925ba57d6ba325f262879b9867c709fdbb6036a2d0969874b9e54e24b9b3e"},
        Pinned{"paper_taylor",
               "scenarios/paper_depth_keeping.yaml --set controller.linearization=taylor",
               "b2c9627f0d54ca1724e7d92bff08a767e87a8aa2742e554a3ccf6b35d38b3f3b"},
        Pinned{"paper_quasi_lpv_foso",
               "scenarios/paper_depth_keeping.yaml --set controller.linearization=quasi-lpv "
               "--set observer.type=foso",
               "34c3f34cfa9157aaf4621d961d8a104927558330dee749e103547b81b469d6f6"},
        Pinned{"paper_observers", "scenarios/paper_observers.yaml",
               "1b50121ed38ed162318765ea663f9b0c651be3b20d73380404e460199e45641b"},
        Pinned{"mujoco_main_job", "scenarios/dolphin_sea_state_3.yaml",
               "57c8a9f3afb2884d708a6f1c8e392de83eb69636fa768c1b839b1d3246493274"}),
    [](const ::testing::TestParamInfo<Pinned>& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace auvdive
