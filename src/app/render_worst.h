// The worst runs of a finished sweep directory, re-run with rendering
// (src/sim/sweep_worst.h): shared by `auvdive sweep --render-worst` and
// `auvdive render-worst`.
#pragma once

#include <string>

#include "src/sim/sweep.h"

namespace auvdive::app {

// Re-runs the n worst runs of sweep `sw` recorded in dir/runs.jsonl by
// `metric` into dir/worst/<index>/ with video.mp4 and contact_sheet.png,
// and writes dir/worst/worst.md. Prints what it did (unless quiet) and
// returns the exit status: 0 done, 1 a run or a render failed, 2 bad input
// (thrown as ScenarioError: no runs.jsonl, a bad metric, a non-MuJoCo
// plant).
int render_worst_runs(const Sweep& sw, const std::string& dir, int n, const std::string& metric,
                      bool quiet);

}  // namespace auvdive::app
