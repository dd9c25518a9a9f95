// One run of a scenario into a run directory:
//
//   scenario.yaml   the resolved scenario (every default written out)
//   log.csv         one row per control period from t = 0 (byte-reproducible)
//   timing.csv      wall-clock solve time per control period (not reproducible)
//   summary.json    status and metrics
//   figures/*.png   depth and pitch, elevators, estimation, wave loads
//
// Everything computed before a failure is written; the status says why.
#pragma once

#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "src/sim/closed_loop.h"
#include "src/sim/metrics.h"

namespace auvdive {

struct RunOptions {
  std::string out_dir;  // "" = write nothing (sweeps keep only the summary)
  bool quiet = false;   // no progress bar
  bool figures = true;
  std::string progress_label = "run";
  // When set, the commands come from here instead of the scenario's
  // controller (LoopHooks::command; logged with qp_status "external").
  ClosedLoop::CommandFn command;
};

struct RunOutcome {
  bool ok = false;
  std::string status;
  Metrics metrics;
  nlohmann::json summary;
  LoopResult loop;
};

// Builds the parts, runs the loop, writes the files. Throws ScenarioError
// for a scenario that cannot be built; a failure during the run is in the
// outcome (ok = false), with the files written.
RunOutcome execute_run(const Scenario& s, const RunOptions& opt);

// The wall-clock limit a run's controller solves under (controller.npc.max_time
// for NPC, else 0). Non-zero makes log.csv depend on the machine's load:
// summary.json then says "reproducible": false.
double wall_clock_limit(const Scenario& s);

// The summary.json object of a finished loop.
nlohmann::json make_summary(const Scenario& s, const LoopResult& loop, const Metrics& m);

// The header and one row of log.csv (shared by writers and tests).
// The plant's own columns (Plant::log_columns) follow the common ones.
std::string log_csv_header(std::span<const char* const> plant_columns = {});
std::string log_csv_row(const LogRow& r);

// The standard figures of a run into dir/figures; returns false and the
// reason on failure.
bool write_run_figures(const Scenario& s, const std::vector<LogRow>& rows, const std::string& dir,
                       std::string* error);

}  // namespace auvdive
