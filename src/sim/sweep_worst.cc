#include "src/sim/sweep_worst.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

namespace auvdive {

std::vector<WorstRun> worst_runs(const SweepRecords& records, const std::string& metric, int n) {
  if (n < 1) throw ScenarioError("--render-worst " + std::to_string(n) + ": expected N >= 1");
  std::vector<WorstRun> all;
  bool any = false;
  for (const auto& [index, rec] : records) {
    const std::string status = rec.value("status", std::string("?"));
    if (status.rfind("error", 0) == 0) continue;
    WorstRun w;
    w.index = index;
    w.status = status;
    w.controller = rec.value("controller", std::string("?"));
    w.value = rec.contains("metrics") ? sweep_metric(rec["metrics"], metric) : NAN;
    any = any || !std::isnan(w.value);
    all.push_back(w);
  }
  if (!all.empty() && !any) {
    throw ScenarioError("--by " + metric +
                        ": no run has this metric (summary metrics such as depth_rmse_settled, "
                        "depth_iae, max_abs_pitch, violations.depth)");
  }
  // the largest first, NaN before everything; ties by index
  std::stable_sort(all.begin(), all.end(), [](const WorstRun& a, const WorstRun& b) {
    const bool an = std::isnan(a.value), bn = std::isnan(b.value);
    if (an != bn) return an;
    if (an) return false;
    return a.value > b.value;
  });
  if (static_cast<int>(all.size()) > n) all.resize(n);
  return all;
}

std::string worst_runs_table(const std::vector<WorstRun>& worst, const std::string& metric) {
  std::ostringstream md;
  md << "| rank | run | " << metric << " | controller | status | directory |\n";
  md << "|---|---|---|---|---|---|\n";
  int rank = 1;
  for (const WorstRun& w : worst) {
    char value[64];
    if (std::isnan(w.value)) {
      std::snprintf(value, sizeof value, "n/a");
    } else {
      std::snprintf(value, sizeof value, "%.6g", w.value);
    }
    md << "| " << rank++ << " | " << w.index << " | " << value << " | " << w.controller << " | "
       << w.status << " | worst/" << w.index << "/ |\n";
  }
  return md.str();
}

}  // namespace auvdive
