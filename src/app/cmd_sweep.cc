// auvdive sweep SWEEP.yaml [--jobs N] [--shard I/N] [--out DIR] [--set k=v]... [--quiet]
//                          [--only INDEX] [--render-worst N [--by METRIC]]
// auvdive merge DIR... --out DIR
#include <algorithm>
#include <charconv>
#include <cstdio>
#include <limits>
#include <set>
#include <thread>

#include "src/app/commands.h"
#include "src/app/render_worst.h"
#include "src/sim/interrupt.h"
#include "src/sim/run_directory.h"
#include "src/sim/sweep.h"

namespace auvdive::app {
namespace {

struct SweepArgs {
  std::string sweep;
  int jobs = 0;
  std::string shard;
  std::string out;
  std::vector<std::string> sets;
  bool quiet = false;
  long only = -1;
  int render_worst = 0;
  std::string by = "depth_rmse_settled";
};

// "I/N" with 1 <= I <= N.
void parse_shard(const std::string& text, int* index, int* count) {
  // Whole decimal numbers that fit an int (sscanf's %d overflows silently).
  int i = 0, n = 0;
  const char* begin = text.data();
  const char* end = text.data() + text.size();
  const char* slash = std::find(begin, end, '/');
  const auto a = std::from_chars(begin, slash, i);
  const auto b = slash == end ? std::from_chars_result{slash, std::errc::invalid_argument}
                              : std::from_chars(slash + 1, end, n);
  const bool numbers = a.ec == std::errc() && a.ptr == slash && b.ec == std::errc() && b.ptr == end;
  if (!numbers || n < 1 || i < 1 || i > n) {
    throw ScenarioError("--shard " + text + ": expected I/N with 1 <= I <= N <= " +
                        std::to_string(std::numeric_limits<int>::max()) + " (e.g. 2/8)");
  }
  *index = i;
  *count = n;
}

// A rate in [0, 1] (or null) as a percentage.
std::string percent(const nlohmann::ordered_json& rate) {
  if (!rate.is_number()) return "-";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f %%", 100.0 * rate.get<double>());
  return buf;
}

// Prints the per-controller pass rates of a summary.
void print_rates(const nlohmann::ordered_json& s) {
  for (const auto& [name, c] : s["by_controller"].items()) {
    const auto& median = c["depth_rmse_settled"]["median"];
    std::printf("  %-8s %6ld runs, pass %8s, median depth RMSE settled %s m\n", name.c_str(),
                c["runs"].get<long>(), percent(c["pass_rate"]).c_str(),
                median.is_number() ? std::to_string(median.get<double>()).c_str() : "-");
  }
}

// One run of the sweep alone: its record on stdout, a run directory with --out.
int run_one(const Sweep& sw, const SweepArgs& a) {
  const SweepRun run = make_sweep_run(sw, a.only);
  RunOptions ro;
  ro.out_dir = a.out;
  ro.quiet = a.quiet;
  ro.progress_label = sw.name + " run " + std::to_string(run.index);
  nlohmann::ordered_json rec;
  bool ok = false;
  try {
    const RunOutcome out = execute_run(run.scenario, ro);
    rec = sweep_record(sw, run, out);
    ok = out.ok;
  } catch (const ScenarioError&) {
    throw;
  } catch (const std::exception& e) {
    rec = sweep_error_record(sw, run, e.what());
  }
  if (rec.value("status", "") == kInterruptedStatus) {
    std::fprintf(stderr, "auvdive sweep: run %ld interrupted by signal %d\n", run.index,
                 interrupt_signal());
    return interrupt_exit_status();
  }
  std::printf("%s\n", rec.dump().c_str());
  if (!a.quiet) {
    std::fprintf(stderr, "run %ld of %s: %s, %s\n  repeat it with: %s\n", run.index,
                 sw.name.c_str(), rec["status"].get<std::string>().c_str(),
                 rec["pass"].get<bool>() ? "pass" : "fail", reproduce_command(sw, run).c_str());
    if (!a.out.empty()) std::fprintf(stderr, "  wrote %s\n", a.out.c_str());
  }
  return ok ? 0 : 1;
}

int sweep_command(const SweepArgs& a) {
  install_interrupt_handlers();  // SIGINT/SIGTERM: no new runs, running ones abandoned
  const Sweep sw = load_sweep(a.sweep, a.sets);
  if (a.only >= 0) return run_one(sw, a);

  SweepOptions opt;
  opt.jobs =
      a.jobs > 0 ? a.jobs : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  if (!a.shard.empty()) parse_shard(a.shard, &opt.shard_index, &opt.shard_count);
  opt.out_dir = a.out.empty() ? default_output_directory(a.sweep, sw.name) : a.out;
  opt.quiet = a.quiet;
  const SweepOutcome r = run_sweep(sw, opt);

  if (!r.figure_error.empty()) {
    std::fprintf(stderr, "auvdive sweep: figures: %s\n", r.figure_error.c_str());
  }
  if (!a.quiet) {
    const auto& s = r.summary;
    std::printf(
        "%s: %ld runs in this shard (%ld resumed, %ld run now) in %.1f s; %ld of %ld "
        "runs of the sweep done, pass rate %s\n",
        sw.name.c_str(), r.shard_runs, r.resumed, r.executed, r.wall_time_s,
        s["completed"].get<long>(), s["total_runs"].get<long>(), percent(s["pass_rate"]).c_str());
    print_rates(s);
    std::printf("  wrote %s\n", opt.out_dir.c_str());
  }
  if (r.interrupted) {
    std::fprintf(stderr,
                 "auvdive sweep: interrupted by signal %d: %ld runs done in this shard, the "
                 "running ones abandoned; %s is consistent: run the same command to resume\n",
                 interrupt_signal(), r.resumed + r.executed, opt.out_dir.c_str());
    return interrupt_exit_status();
  }
  if (r.errors > 0) {
    std::fprintf(
        stderr,
        "auvdive sweep: %ld runs could not be run (status \"error: ...\" in %s/runs.jsonl; "
        "they are run again when the sweep is resumed)\n",
        r.errors, opt.out_dir.c_str());
    return 1;
  }
  if (a.render_worst > 0) {
    const int worst = render_worst_runs(sw, opt.out_dir, a.render_worst, a.by, a.quiet);
    if (worst != 0) return worst;
  }
  return r.figure_error.empty() ? 0 : 1;
}

void register_sweep(CLI::App& app, int* exit_code) {
  auto args = std::make_shared<SweepArgs>();
  CLI::App* cmd = app.add_subcommand(
      "sweep", "Run a Monte Carlo / grid sweep of a scenario on several threads (resumable)");
  cmd->add_option("sweep", args->sweep, "Sweep file (YAML)")->required();
  cmd->add_option("--jobs,-j", args->jobs, "Threads (default: the hardware's)")
      ->check(CLI::Range(1, 1024));
  cmd->add_option("--shard", args->shard,
                  "Run only the share I of N: indices with index % N == I-1");
  cmd->add_option("--out", args->out, "Results directory (default renders/<sweep name>)");
  cmd->add_option("--set", args->sets,
                  "Override a sweep key (runs=10) or a base scenario key (base.duration=20); "
                  "repeatable")
      ->take_all()
      ->allow_extra_args(false);
  cmd->add_flag("--quiet,-q", args->quiet, "No progress bar and no summary on stdout");
  cmd->add_option("--only", args->only,
                  "Run one index alone: its record on stdout, a run directory with --out")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--render-worst", args->render_worst,
                  "Then re-run the N worst runs with rendering into OUT/worst/<index>/ (also on "
                  "a finished directory)")
      ->check(CLI::Range(1, 1000));
  cmd->add_option("--by", args->by,
                  "The summary metric of --render-worst, largest worst (default "
                  "depth_rmse_settled)");
  cmd->callback([args, exit_code] { *exit_code = sweep_command(*args); });
}

struct MergeArgs {
  std::vector<std::string> dirs;
  std::string out;
  bool quiet = false;
};

// Indices as ranges: "2, 6, 9-12".
std::string index_ranges(const std::vector<long>& indices) {
  std::string out;
  for (size_t k = 0; k < indices.size();) {
    size_t e = k;
    while (e + 1 < indices.size() && indices[e + 1] == indices[e] + 1) ++e;
    if (!out.empty()) out += ", ";
    out += std::to_string(indices[k]);
    if (e > k) out += "-" + std::to_string(indices[e]);
    k = e + 1;
  }
  return out;
}

// "shards 2/4, 3/4" of the indices when the inputs were shards of N.
std::string shards_of(const std::vector<long>& indices, int count) {
  if (count < 1) return "";
  std::set<long> shards;
  for (long i : indices) shards.insert(i % count + 1);
  std::string out;
  for (long s : shards) {
    out += (out.empty() ? "" : ", ") + std::to_string(s) + "/" + std::to_string(count);
  }
  return (shards.size() == 1 ? " (shard " : " (shards ") + out + ")";
}

int merge_command(const MergeArgs& a) {
  const SweepOutcome r = merge_sweeps(a.dirs, a.out);
  if (!r.figure_error.empty()) {
    std::fprintf(stderr, "auvdive merge: figures: %s\n", r.figure_error.c_str());
  }
  if (!a.quiet) {
    const auto& s = r.summary;
    std::printf("%s: merged %zu directories: %ld of %ld runs, pass rate %s\n",
                s["sweep"].get<std::string>().c_str(), a.dirs.size(), s["completed"].get<long>(),
                s["total_runs"].get<long>(), percent(s["pass_rate"]).c_str());
    print_rates(s);
    std::printf("  wrote %s\n", a.out.c_str());
  }
  // an incomplete study is not passed off as a smaller complete one
  const long total = r.summary["total_runs"].get<long>();
  if (!r.missing.empty()) {
    std::fprintf(stderr,
                 "auvdive merge: %zu of %ld runs are missing: index %s%s; %s holds the other "
                 "%ld. Run the missing shards again (the same command resumes its directory) "
                 "and merge again, or run one index with `auvdive sweep SWEEP --only INDEX`\n",
                 r.missing.size(), total, index_ranges(r.missing).c_str(),
                 shards_of(r.missing, r.shard_count).c_str(), a.out.c_str(),
                 total - static_cast<long>(r.missing.size()));
  }
  if (!r.error_runs.empty()) {
    std::fprintf(stderr,
                 "auvdive merge: %zu of %ld runs could not be run: index %s (status \"error: "
                 "...\" in %s/runs.jsonl)\n",
                 r.error_runs.size(), total, index_ranges(r.error_runs).c_str(), a.out.c_str());
  }
  return r.missing.empty() && r.error_runs.empty() && r.figure_error.empty() ? 0 : 1;
}

void register_merge(CLI::App& app, int* exit_code) {
  auto args = std::make_shared<MergeArgs>();
  CLI::App* cmd = app.add_subcommand(
      "merge", "Combine sweep result directories (shards) into one sorted result");
  cmd->add_option("dirs", args->dirs, "Result directories of one sweep")->required();
  cmd->add_option("--out", args->out, "Output directory")->required();
  cmd->add_flag("--quiet,-q", args->quiet, "No summary on stdout");
  cmd->callback([args, exit_code] { *exit_code = merge_command(*args); });
}

const CommandRegistrar kSweep(70, register_sweep);
const CommandRegistrar kMerge(71, register_merge);

}  // namespace
}  // namespace auvdive::app
