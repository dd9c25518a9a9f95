// Comparison of finished runs: overlaid figures like the paper's Fig. 4
// (depth and pitch) and Fig. 5 (bow and stern elevators), and a markdown
// table of their metrics.
#pragma once

#include <string>
#include <vector>

namespace auvdive {

struct CompareResult {
  std::string table;               // the markdown table (also written to metrics.md)
  std::vector<std::string> files;  // what was written
};

// Reads each run directory (summary.json, log.csv, timing.csv) and writes
// out_dir/fig4_depth_pitch.png, out_dir/fig5_elevators.png and
// out_dir/metrics.md. Throws std::runtime_error naming a directory or file
// that is missing or malformed.
CompareResult compare_runs(const std::vector<std::string>& run_dirs, const std::string& out_dir);

}  // namespace auvdive
