// Running a sweep on a pool of threads, resuming it, merging shards.
#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <set>
#include <sstream>
#include <thread>

#include "src/report/output_file.h"
#include "src/sim/closed_loop.h"
#include "src/sim/interrupt.h"
#include "src/sim/ocean_setup.h"
#include "src/sim/progress.h"
#include "src/sim/sweep.h"
#include "src/sim/sweep_lock.h"

namespace auvdive {
namespace {

namespace fs = std::filesystem;
using nlohmann::ordered_json;
using Clock = std::chrono::steady_clock;

std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// The sweep a results directory holds (its sweep.yaml), if any.
bool read_dir_sweep(const fs::path& dir, Sweep* out) {
  const fs::path p = dir / "sweep.yaml";
  if (!fs::exists(p)) return false;
  *out = parse_sweep(read_text(p), p.string());
  return true;
}

// Builds the loop parts of one run and throws them away: a run that cannot
// be built is found before the sweep starts, not a thousand times over.
void preflight(const Sweep& sw, const SweepRun& run) {
  try {
    const RunModel model = build_run_model(run.scenario);
    ClosedLoop parts(model);
  } catch (const std::exception& e) {
    throw ScenarioError((sw.source.empty() ? sw.name : sw.source) + ": run " +
                        std::to_string(run.index) + " cannot be built: " + e.what());
  }
}

// One run of each distinct combination of the non-numeric drawn values
// (controller.type, observer.type, ...), the first in index order.
std::vector<const SweepRun*> structural_variants(const Sweep& sw,
                                                 const std::vector<SweepRun>& runs) {
  std::set<std::string> seen;
  std::vector<const SweepRun*> out;
  for (const SweepRun& r : runs) {
    std::string key;
    for (size_t i = 0; i < sw.parameters.size() && i < r.overrides.size(); ++i) {
      if (!sw.parameters[i].numeric()) key += r.overrides[i].value + "\n";
    }
    if (seen.insert(key).second) out.push_back(&r);
  }
  return out;
}

// Every record is what the sweep draws for its index: a record that was
// altered (or written by another sweep) is not trusted.
void check_records(const Sweep& sw, const RunsFile& rf, const std::string& path) {
  for (const auto& [index, rec] : rf.records) {
    const std::string bad = check_sweep_record(sw, rec);
    if (!bad.empty()) {
      const auto line = rf.line_of.find(index);
      throw ScenarioError(path + ": line " +
                          std::to_string(line == rf.line_of.end() ? 0 : line->second) + ": " + bad +
                          "; the record was altered or belongs to another sweep");
    }
  }
}

bool is_error_record(const ordered_json& rec) {
  return rec.value("status", "").compare(0, 6, "error:") == 0;
}

std::string pass_text(long done, long passed) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "pass %.1f %%", done > 0 ? 100.0 * passed / done : 0.0);
  return buf;
}

// The N of the inputs' `--shard I/N` (their summary.json) when they all
// name the same one, else 0.
int recorded_shard_count(const std::vector<std::string>& dirs) {
  int count = 0;
  for (const std::string& d : dirs) {
    const fs::path p = fs::path(d) / "summary.json";
    if (!fs::exists(p)) continue;
    const ordered_json s = ordered_json::parse(read_text(p), nullptr, false);
    int i = 0, n = 0;
    if (!s.is_object() || !s.contains("shard") || !s["shard"].is_string() ||
        std::sscanf(s["shard"].get<std::string>().c_str(), "%d/%d", &i, &n) != 2 || n < 1) {
      return 0;
    }
    if (count != 0 && n != count) return 0;
    count = n;
  }
  return count;
}

}  // namespace

SweepOutcome run_sweep(const Sweep& sw, const SweepOptions& opt) {
  const auto wall_start = Clock::now();
  if (opt.jobs < 1 || opt.jobs > 1024) {
    throw ScenarioError("--jobs " + std::to_string(opt.jobs) + ": expected 1 to 1024 threads");
  }
  if (opt.shard_count < 1 || opt.shard_index < 1 || opt.shard_index > opt.shard_count) {
    throw ScenarioError("--shard " + std::to_string(opt.shard_index) + "/" +
                        std::to_string(opt.shard_count) + ": expected I/N with 1 <= I <= N");
  }
  if (opt.out_dir.empty()) throw ScenarioError("--out: a results directory is required");
  const fs::path dir(opt.out_dir);
  const fs::path runs_path = dir / "runs.jsonl";
  // one writer: the lock is held until the results are written
  const SweepDirectoryLock lock_dir(opt.out_dir);

  // a directory of another sweep is not resumed
  Sweep existing;
  if (read_dir_sweep(dir, &existing)) {
    check_sweep_inputs(existing, sw, opt.out_dir);
    if (existing.fingerprint() != sw.fingerprint()) {
      throw ScenarioError(opt.out_dir + " holds results of another sweep (fingerprint " +
                          existing.fingerprint() + ", this sweep " + sw.fingerprint() +
                          "); choose another --out or remove it");
    }
  } else if (fs::exists(runs_path)) {
    throw ScenarioError(runs_path.string() +
                        " exists without sweep.yaml beside it: cannot tell which sweep it holds");
  }

  // what is done already; an interrupted last line is cut off
  RunsFile done = read_runs_jsonl(runs_path.string());
  check_records(sw, done, runs_path.string());
  SweepOutcome outcome;
  outcome.records = done.records;

  // runs that could not be run (status "error: ...", e.g. a model file
  // that was briefly missing) are run again
  std::vector<long> pending;
  std::set<long> retried;
  for (long i = opt.shard_index - 1; i < sw.total_runs(); i += opt.shard_count) {
    ++outcome.shard_runs;
    const auto it = done.records.find(i);
    if (it == done.records.end()) {
      pending.push_back(i);
    } else if (is_error_record(it->second)) {
      pending.push_back(i);
      retried.insert(i);
    } else {
      ++outcome.resumed;
    }
  }
  outcome.retried = static_cast<long>(retried.size());

  // every scenario validated, every kind of run built once, before any runs
  const std::vector<SweepRun> runs = validate_sweep_runs(sw, pending);
  for (const SweepRun* r : structural_variants(sw, runs)) preflight(sw, *r);

  create_output_directory(dir.string());
  write_output_file((dir / "sweep.yaml").string(), sw.canonical_yaml());
  if (done.dropped_tail || !retried.empty()) {
    // without the cut last line and the records of the runs run again
    std::string text;
    for (const std::string& line : done.lines) {
      const long index = ordered_json::parse(line).at("index").get<long>();
      if (!retried.count(index)) text += line + "\n";
    }
    replace_output_file(runs_path.string(), text);
    for (long i : retried) outcome.records.erase(i);
  }

  OutputFile log(runs_path.string(), OutputFile::Mode::kAppend);
  log.check();

  // the pool: each thread takes the next pending run, runs it without
  // files, and appends its record (one write, flushed) under the lock
  std::mutex lock;
  std::atomic<size_t> next{0};
  std::atomic<bool> io_failed{false};
  long finished = 0, passed = 0;
  ProgressBar bar("sweep " + sw.name, static_cast<double>(runs.size()), opt.quiet);
  auto worker = [&] {
    // after SIGINT/SIGTERM no new run starts
    for (size_t k; !io_failed && !interrupt_requested() && (k = next.fetch_add(1)) < runs.size();) {
      const SweepRun& run = runs[k];
      ordered_json rec;
      try {
        RunOptions ro;
        ro.out_dir = "";
        ro.quiet = true;
        ro.figures = false;
        rec = sweep_record(sw, run, execute_run(run.scenario, ro));
      } catch (const std::exception& e) {
        rec = sweep_error_record(sw, run, e.what());
      }
      // a run stopped by the signal is abandoned, not recorded: it runs on resume
      if (interrupt_requested() && rec.value("status", "") == kInterruptedStatus) return;
      const std::string line = rec.dump() + "\n";
      std::lock_guard<std::mutex> guard(lock);
      log.write(line);
      log.flush();
      if (!log.ok()) {
        io_failed = true;
        return;
      }
      const bool ok = rec.value("pass", false);
      outcome.records[run.index] = std::move(rec);
      ++finished;
      passed += ok ? 1 : 0;
      bar.update(static_cast<double>(finished), std::to_string(finished) + "/" +
                                                    std::to_string(runs.size()) + " runs, " +
                                                    pass_text(finished, passed));
    }
  };
  const int threads =
      static_cast<int>(std::min<size_t>(opt.jobs, std::max<size_t>(1, runs.size())));
  std::vector<std::thread> pool;
  for (int t = 0; t < threads; ++t) pool.emplace_back(worker);
  for (std::thread& t : pool) t.join();
  bar.finish(std::to_string(finished) + "/" + std::to_string(runs.size()) + " runs, " +
             pass_text(finished, passed));
  // a record that could not be written is reported after the tables of the
  // records that were (which are the lines of runs.jsonl) are written
  OutputFailures failures;
  failures.attempt([&] { log.close(); });
  outcome.executed = finished;
  outcome.interrupted = interrupt_requested();
  // the errors of every run in the directory, not only of this invocation
  for (const auto& [index, rec] : outcome.records) outcome.errors += is_error_record(rec) ? 1 : 0;

  // the tables and figures from all records, sorted by index
  outcome.wall_time_s = std::chrono::duration<double>(Clock::now() - wall_start).count();
  SweepInvocation inv;
  inv.wall_time_s = outcome.wall_time_s;
  inv.executed = outcome.executed;
  inv.jobs = threads;
  if (opt.shard_count > 1) {
    inv.shard = std::to_string(opt.shard_index) + "/" + std::to_string(opt.shard_count);
  }
  failures.attempt(
      [&] { write_sweep_results(sw, outcome.records, opt.out_dir, inv, &outcome.figure_error); });
  outcome.summary = sweep_summary(sw, outcome.records, inv);
  failures.throw_if_any();
  return outcome;
}

SweepOutcome merge_sweeps(const std::vector<std::string>& dirs, const std::string& out_dir) {
  const auto wall_start = Clock::now();
  if (dirs.empty()) throw ScenarioError("merge: no result directories given");
  if (out_dir.empty()) throw ScenarioError("merge: --out: a results directory is required");

  // one sweep: the same fingerprint everywhere (the most draws win)
  Sweep sw;
  std::string first;
  for (const std::string& d : dirs) {
    Sweep s;
    if (!read_dir_sweep(d, &s)) {
      throw ScenarioError(d + ": no sweep.yaml: not a sweep results directory");
    }
    if (first.empty()) {
      sw = s;
      first = d;
    } else if (s.fingerprint() != sw.fingerprint()) {
      throw ScenarioError(d + " holds another sweep than " + first + " (fingerprints " +
                          s.fingerprint() + " and " + sw.fingerprint() + ")");
    } else if (s.runs > sw.runs) {
      sw = s;
    }
  }

  // an output directory with runs of its own must be one of the inputs
  auto same = [](const std::string& a, const std::string& b) {
    std::error_code ec;
    return fs::exists(a) && fs::exists(b) && fs::equivalent(a, b, ec);
  };
  if (fs::exists(fs::path(out_dir) / "runs.jsonl") &&
      std::none_of(dirs.begin(), dirs.end(),
                   [&](const std::string& d) { return same(d, out_dir); })) {
    throw ScenarioError(out_dir +
                        " already holds runs.jsonl; name it among the inputs to merge "
                        "into it, or choose another --out");
  }

  const SweepDirectoryLock lock_dir(out_dir);

  // the union of the records; one index twice must be the same run
  SweepOutcome outcome;
  std::map<long, std::string> origin;
  for (const std::string& d : dirs) {
    const RunsFile rf = read_runs_jsonl((fs::path(d) / "runs.jsonl").string());
    check_records(sw, rf, (fs::path(d) / "runs.jsonl").string());
    for (const auto& [index, rec] : rf.records) {
      const auto [it, inserted] = outcome.records.emplace(index, rec);
      if (!inserted && it->second.dump() != rec.dump()) {
        throw ScenarioError("run " + std::to_string(index) + " is in " + origin[index] + " and " +
                            d + " with different content");
      }
      if (inserted) origin[index] = d;
    }
  }
  outcome.shard_runs = sw.total_runs();
  outcome.resumed = static_cast<long>(outcome.records.size());
  // what the inputs lack or could not run: a failed or cancelled shard
  for (long i = 0; i < sw.total_runs(); ++i) {
    if (!outcome.records.count(i)) outcome.missing.push_back(i);
  }
  for (const auto& [index, rec] : outcome.records) {
    if (index < sw.total_runs() && is_error_record(rec)) outcome.error_runs.push_back(index);
  }
  outcome.errors = static_cast<long>(outcome.error_runs.size());
  outcome.shard_count = recorded_shard_count(dirs);

  create_output_directory(out_dir);
  write_output_file((fs::path(out_dir) / "sweep.yaml").string(), sw.canonical_yaml());
  write_runs_jsonl(outcome.records, (fs::path(out_dir) / "runs.jsonl").string());
  outcome.wall_time_s = std::chrono::duration<double>(Clock::now() - wall_start).count();
  SweepInvocation inv;
  inv.wall_time_s = outcome.wall_time_s;
  write_sweep_results(sw, outcome.records, out_dir, inv, &outcome.figure_error);
  outcome.summary = sweep_summary(sw, outcome.records, inv);
  return outcome;
}

}  // namespace auvdive
