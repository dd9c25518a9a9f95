// auvdive benchmark [--controllers LIST] [--out DIR] [--jobs N] [--quick] [--shard I/N]
//                   [--base FILE] [--set key=value]... [--quiet]
//
// The depth-keeping benchmark (src/sim/benchmark.h): the suite's sweeps
// into DIR/runs/, then DIR/leaderboard.json, leaderboard.md and figures/.
#include <algorithm>
#include <charconv>
#include <cstdio>
#include <thread>

#include "src/app/commands.h"
#include "src/sim/benchmark.h"
#include "src/sim/interrupt.h"

namespace auvdive::app {
namespace {

struct BenchmarkArgs {
  std::string controllers;
  std::string out;
  std::string base = "scenarios/benchmark/base.yaml";
  std::string shard;
  int jobs = 0;
  bool quick = false;
  bool quiet = false;
  std::vector<std::string> sets;
};

int benchmark_command(const BenchmarkArgs& a) {
  install_interrupt_handlers();
  BenchmarkOptions opt;
  opt.controllers = benchmark_controllers(a.controllers);
  opt.base = a.base;
  opt.sets = a.sets;
  opt.quick = a.quick;
  opt.quiet = a.quiet;
  opt.jobs =
      a.jobs > 0 ? a.jobs : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  opt.out_dir = a.out.empty() ? (a.quick ? "renders/benchmark-quick" : "renders/benchmark") : a.out;
  if (!a.shard.empty()) {
    const char* b = a.shard.data();
    const char* e = b + a.shard.size();
    const char* slash = std::find(b, e, '/');
    const auto r1 = std::from_chars(b, slash, opt.shard_index);
    const auto r2 = slash == e ? std::from_chars_result{e, std::errc::invalid_argument}
                               : std::from_chars(slash + 1, e, opt.shard_count);
    if (r1.ec != std::errc() || r1.ptr != slash || r2.ec != std::errc() || r2.ptr != e ||
        opt.shard_count < 1 || opt.shard_index < 1 || opt.shard_index > opt.shard_count) {
      throw ScenarioError("--shard " + a.shard + ": expected I/N with 1 <= I <= N (e.g. 2/8)");
    }
  }
  const BenchmarkOutcome r = run_benchmark(opt);
  if (r.interrupted) {
    std::fprintf(stderr,
                 "auvdive benchmark: interrupted by signal %d: %ld runs done, the running ones "
                 "abandoned; run the same command to resume into %s\n",
                 interrupt_signal(), r.resumed + r.executed, opt.out_dir.c_str());
    return interrupt_exit_status();
  }
  if (r.errors > 0) {
    std::fprintf(stderr,
                 "auvdive benchmark: %ld runs could not be run (status \"error: ...\" in "
                 "%s/runs/*/*/runs.jsonl; they run again when the benchmark is resumed)\n",
                 r.errors, opt.out_dir.c_str());
    return 1;
  }
  if (!r.figure_error.empty()) {
    std::fprintf(stderr, "auvdive benchmark: figures: %s\n", r.figure_error.c_str());
  }
  if (!a.quiet) {
    std::printf("benchmark: %ld runs (%ld resumed, %ld run now) in %.1f s\n",
                r.resumed + r.executed, r.resumed, r.executed, r.wall_time_s);
    if (r.complete) {
      for (const auto& [name, per] : r.leaderboard["results"].items()) {
        for (const auto& [ss, res] : per.items()) {
          const auto& m = res["depth_rmse"]["mean"];
          const auto& q = res["ratio_to_bound"];
          std::printf("  %-10s %s depth RMSE %s m (%s x the LQG bound)\n", name.c_str(), ss.c_str(),
                      m.is_number() ? std::to_string(m.get<double>()).c_str() : "-",
                      q.is_number() ? std::to_string(q.get<double>()).c_str() : "-");
        }
      }
      std::printf("  wrote %s/leaderboard.md, leaderboard.json, figures/\n", opt.out_dir.c_str());
    } else {
      std::printf("  shard %d/%d done into %s/runs; the leaderboard needs every run\n",
                  opt.shard_index, opt.shard_count, opt.out_dir.c_str());
    }
  }
  return r.figure_error.empty() ? 0 : 1;
}

void register_benchmark(CLI::App& app, int* exit_code) {
  auto args = std::make_shared<BenchmarkArgs>();
  CLI::App* cmd = app.add_subcommand(
      "benchmark",
      "Run the depth-keeping benchmark suite for a list of controllers (resumable) and write "
      "the leaderboard with the LQG lower bound");
  cmd->add_option(
      "--controllers", args->controllers,
      "Comma-separated: pid, pc-nmol, npc, pc-nmol-wave, or NAME=KEY=VALUE;KEY=VALUE... "
      "(scenario keys); default pid,pc-nmol,npc");
  cmd->add_option("--out", args->out,
                  "Results directory (default renders/benchmark, renders/benchmark-quick)");
  cmd->add_option("--jobs,-j", args->jobs, "Threads (default: the hardware's)")
      ->check(CLI::Range(1, 1024));
  cmd->add_flag("--quick", args->quick, "The small test suite (under a minute)");
  cmd->add_option("--shard", args->shard, "Run only the share I of N of every sweep");
  cmd->add_option("--base", args->base,
                  "The base scenario (default scenarios/benchmark/base.yaml)");
  cmd->add_flag("--quiet,-q", args->quiet, "No progress bars and no summary on stdout");
  add_set_option(cmd, &args->sets);
  cmd->callback([args, exit_code] { *exit_code = benchmark_command(*args); });
}

const CommandRegistrar kBenchmark(72, register_benchmark);

}  // namespace
}  // namespace auvdive::app
