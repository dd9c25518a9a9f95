// The worst runs of a sweep by one metric, for a reviewer to look at:
// `auvdive sweep ... --render-worst N [--by METRIC]` and
// `auvdive render-worst SWEEP_DIR N [--by METRIC]` re-run them with
// rendering into SWEEP_DIR/worst/<index>/ (the same scenario and seeds give
// the same run, byte for byte) and list them in SWEEP_DIR/worst/worst.md.
#pragma once

#include <string>
#include <vector>

#include "src/sim/sweep.h"

namespace auvdive {

struct WorstRun {
  long index = 0;
  double value = 0;  // the metric (NaN: the run has none, e.g. it lost the vehicle)
  std::string controller;
  std::string status;
};

// The n runs with the largest `metric` (a summary metric path, see
// sweep_metric; e.g. depth_rmse_settled, depth_iae, max_abs_pitch), the
// worst first: a run without the metric (NaN) counts as the worst, ties go
// to the lower index; runs that could not be run (status "error: ...") are
// left out. Fewer than n when the sweep has fewer runs. Throws
// ScenarioError when n < 1 or when no run has the metric (naming it).
std::vector<WorstRun> worst_runs(const SweepRecords& records, const std::string& metric, int n);

// The markdown table of worst.md: rank, index, metric value, controller,
// status, run directory (relative to the sweep directory).
std::string worst_runs_table(const std::vector<WorstRun>& worst, const std::string& metric);

}  // namespace auvdive
