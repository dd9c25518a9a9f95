// End-to-end runs of the NPC controller through `auvdive run`: a forced
// solver failure is logged as `fallback` and the run goes on.
#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <vector>

#include "tests/app/cli_test.h"

namespace auvdive {
namespace {

using testing::read_file;
using testing::run_auvdive;
using testing::temp_dir;

// The qp_status column of a run directory's log.csv.
std::vector<std::string> logged_status(const std::filesystem::path& dir) {
  std::istringstream log(read_file(dir / "log.csv"));
  std::string header, line;
  std::getline(log, header);
  int column = -1, i = 0;
  std::istringstream hs(header);
  for (std::string name; std::getline(hs, name, ','); ++i) {
    if (name == "qp_status") column = i;
  }
  std::vector<std::string> status;
  if (column < 0) return status;
  while (std::getline(log, line)) {
    std::istringstream ls(line);
    std::string cell;
    for (int c = 0; c <= column && std::getline(ls, cell, ','); ++c) {
    }
    status.push_back(cell);
  }
  return status;
}

TEST(NpcRunCommand, ForcedFailureIsLoggedAsFallbackAndTheRunGoesOn) {
  const auto dir = temp_dir("npc-fallback");
  const auto r =
      run_auvdive("run scenarios/paper_npc_vs_pcnmol.yaml --quiet --out '" + dir.string() +
                  "' --set duration=3 --set waves.spectrum=none"
                  " --set controller.npc.force_failure=true");
  ASSERT_EQ(r.status, 0) << r.output;
  const std::vector<std::string> status = logged_status(dir);
  ASSERT_EQ(status.size(), 31u);
  for (const std::string& s : status) EXPECT_EQ(s, "fallback");
  std::filesystem::remove_all(dir);
}

TEST(NpcRunCommand, CalmRunSolvesEverySample) {
  const auto dir = temp_dir("npc-calm");
  const auto r = run_auvdive("run scenarios/paper_npc_vs_pcnmol.yaml --quiet --out '" +
                             dir.string() + "' --set duration=5 --set waves.spectrum=none");
  ASSERT_EQ(r.status, 0) << r.output;
  const std::vector<std::string> status = logged_status(dir);
  ASSERT_EQ(status.size(), 51u);
  for (const std::string& s : status) EXPECT_NE(s, "fallback");
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace auvdive
