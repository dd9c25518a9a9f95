// The built-in benchmark entry pc-nmol-wave is the controller that
// scenarios/dolphin_sea_state_3_offset_free.yaml documents: a tuning
// changed in one place and not the other would make README's leaderboard
// and the scenario's figures describe two different controllers.
#include <gtest/gtest.h>

#include <sstream>
#include <string>

#include "src/sim/benchmark.h"
#include "src/sim/scenario.h"

namespace auvdive {
namespace {

// The `controller:` mapping of a resolved scenario, as scenario_to_yaml
// writes it (every key, nested ones indented).
std::string controller_section(const Scenario& s) {
  std::istringstream in(scenario_to_yaml(s));
  std::string line, out;
  bool inside = false;
  while (std::getline(in, line)) {
    if (!line.empty() && line[0] != ' ' && line[0] != '#') inside = line == "controller:";
    if (inside) out += line + "\n";
  }
  return out;
}

TEST(BenchmarkControllers, WaveEntryIsTheOffsetFreeScenariosController) {
  const std::string dir = std::string(AUVDIVE_SOURCE_DIR) + "/scenarios/";
  const BenchmarkController* entry = nullptr;
  for (const BenchmarkController& c : builtin_benchmark_controllers()) {
    if (c.name == "pc-nmol-wave") entry = &c;
  }
  ASSERT_NE(entry, nullptr);
  const Scenario bench = load_scenario(dir + "benchmark/base.yaml", entry->overrides);
  // The suite's base holds NPC to a fixed iteration budget (npc.max_time 0),
  // which the offset-free scenario, a PC-NMOL run, does not need to say.
  const Scenario documented = load_scenario(dir + "dolphin_sea_state_3_offset_free.yaml",
                                            {{"controller.npc.max_time", "0"}});
  const std::string a = controller_section(bench), b = controller_section(documented);
  ASSERT_NE(a.find("disturbance:"), std::string::npos) << a;
  EXPECT_EQ(a, b);
}

}  // namespace
}  // namespace auvdive
