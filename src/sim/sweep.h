// Monte Carlo and grid sweeps over scenario keys: robustness studies of the
// controllers against a plant that is not their model.
//
// A sweep file names a base scenario, a number of draws (`runs`), a sweep
// seed, distributions or grids over scenario keys (`parameters`) and pass
// criteria (`pass`):
//
//   name: mismatch_sweep
//   base: mujoco_sea_state_3.yaml        # or an inline mapping of scenario keys
//   runs: 100                            # draws per grid point
//   seed: 2017
//   parameters:
//     controller.type: {grid: [pid, pc-nmol]}
//     perturb.mass: {uniform: {min: 0.97, max: 1.03}}
//     perturb.drag: {normal: {mean: 1.0, std: 0.1, clip: [0.7, 1.3]}}
//     sensors.delay_steps: {choice: [0, 1, 2]}
//     waves.spectrum: pierson-moskowitz  # a plain value fixes the key
//   pass:
//     require_status_ok: true
//     max_constraint_violations: 0
//     max_abs_pitch_deg: 10
//
// A text key is drawn by choice or grid too: plant.model: {choice: [a.xml,
// b.xml]} (every file of the list must exist when the sweep is read).
//
// Run numbering. The grid points are the Cartesian product of the grid
// parameters (the first one varies slowest); run `index` is draw
// index / G at grid point index % G, so there are runs x G runs and every
// prefix of the indices covers the grid evenly. All grid points of one draw
// share the draw's random values and seeds (common random numbers: the
// controllers of a grid meet the same vehicles, seas and sensor noise).
//
// Seeds. The draw seed of draw d is the (d+1)-th output of splitmix64
// started at the sweep seed, shifted right by 12 bits (scenario seeds are
// below 2^53). A parameter's draws come from splitmix64 started at
// draw_seed XOR fnv1a64(key), so adding a parameter does not change the
// others' values. The scenario's `seed` and `waves.seed` are the first two
// outputs of splitmix64 started at the draw seed (>> 12), unless the sweep
// lists them under `parameters`.
#pragma once

#include <cstdint>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "src/sim/run.h"
#include "src/sim/scenario.h"

namespace auvdive {

// ---------------------------------------------------------------- sweep file

enum class SweepDistribution { kFixed, kUniform, kNormal, kChoice, kGrid };

// One swept scenario key.
struct SweepParameter {
  std::string key;  // a scenario key path (scenario_keys())
  SweepDistribution kind = SweepDistribution::kFixed;
  double min = 0, max = 0;   // uniform on [min, max)
  double mean = 0, std = 0;  // normal
  bool clipped = false;      // normal truncated to [clip_min, clip_max] (redrawn outside)
  double clip_min = 0, clip_max = 0;
  std::vector<std::string> values;  // fixed (one), choice, grid: YAML flow text of each value

  // True if the values are numbers (uniform, normal, or numeric choices).
  bool numeric() const;
};

// A bound on one summary metric: the run fails if metric > limit (or the
// metric is missing or NaN), except that a metric of a plant log column
// (MetricInfo::column: roll, heading, rudder) missing from a run whose plant
// does not log that column is no failure.
struct PassLimit {
  std::string criterion;  // as in the file, e.g. max_abs_pitch_deg
  std::string metric;     // summary.json key, e.g. max_abs_pitch or violations.depth
  double limit = 0;       // in the metric's units (radians for angles)
  double written = 0;     // as written in the file (degrees for _deg)
};

struct SweepPass {
  bool require_status_ok = true;
  std::vector<PassLimit> limits;
};

// The pass criteria the sweep file knows: criterion name, summary metric,
// factor from the file's unit to the metric's.
struct PassCriterionInfo {
  const char* criterion;
  const char* metric;
  double scale;
};
const std::vector<PassCriterionInfo>& pass_criteria_table();

struct Sweep {
  std::string name;
  std::string source;        // the sweep file ("" if built in code)
  std::string base_source;   // the file the base scenario's relative paths resolve against
  std::string base_yaml;     // the resolved base scenario (scenario_to_yaml, --set base.* applied)
  Scenario base;             // base_yaml parsed: each run is this with its drawn values
  bool base_inline = false;  // the base is a mapping in the sweep file, not a path
  std::vector<Override> base_overrides;  // --set base.KEY=V, as scenario overrides
  std::vector<std::string> sets;         // every --set it was parsed with, as given
  // The content of the files the runs read besides the sweep and base
  // files (the MJCF model and the files it names with file="..."): the
  // name as the scenario gives it (an included file as "MODEL:FILE") ->
  // 16 hex digits of fnv1a64 over the bytes ("missing" if it cannot be
  // read). canonical_yaml() records them as "# input NAME HASH" lines, and
  // parsing such a sweep.yaml restores the recorded values instead of
  // reading the files again, so a results directory keeps what it ran with.
  std::map<std::string, std::string> inputs;
  std::map<std::string, std::string> input_paths;  // name -> the file read (for messages)
  long runs = 1;                                   // draws per grid point
  std::uint64_t seed = 1;
  std::vector<SweepParameter> parameters;  // in file order
  SweepPass pass;

  // The number of grid points (1 without grid parameters).
  long grid_points() const;
  long total_runs() const { return runs * grid_points(); }
  // The resolved sweep as YAML (inline base, every default written out).
  std::string canonical_yaml() const;
  // The identity of the sweep: 16 hex digits of fnv1a64 over
  // canonical_yaml() without `runs` (more draws extend the same sweep),
  // the inputs' content included.
  std::string fingerprint() const;
};

// Parses and validates a sweep file. `sets` are --set overrides:
// `base.KEY=V` overrides a base scenario key, any other path a sweep key
// (`runs=10`, `pass.max_abs_pitch_deg=8`,
// `parameters.perturb.mass={uniform: {min: 0.9, max: 1.1}}`). Throws
// ScenarioError naming the file and key. Does not draw the runs (see
// validate_sweep_runs).
Sweep parse_sweep(const std::string& yaml_text, const std::string& source,
                  const std::vector<std::string>& sets = {});
Sweep load_sweep(const std::string& path, const std::vector<std::string>& sets = {});

// ---------------------------------------------------------------- seeds

// Advances a splitmix64 state and returns the next output.
std::uint64_t splitmix64_next(std::uint64_t& state);
// 64-bit FNV-1a of a string.
std::uint64_t fnv1a64(const std::string& text);
// The draw seed of draw `draw` (see the header comment).
std::uint64_t sweep_draw_seed(std::uint64_t sweep_seed, long draw);

// ---------------------------------------------------------------- runs

struct SweepRun {
  long index = 0;
  long draw = 0;
  long point = 0;
  std::uint64_t seed = 0;           // the draw seed
  std::vector<Override> overrides;  // drawn values and derived seeds, as --set overrides
  Scenario scenario;                // the base with the overrides, validated
};

// Draws run `index` (0 <= index < total_runs()) and validates its scenario.
// Throws ScenarioError naming the sweep file, the run and the key.
SweepRun make_sweep_run(const Sweep& sw, long index);

// Draws and validates the runs of the given indices.
std::vector<SweepRun> validate_sweep_runs(const Sweep& sw, const std::vector<long>& indices);

// An `auvdive run` command line that repeats the run, or "" when the base
// scenario is inline in the sweep file.
std::string reproduce_command(const Sweep& sw, const SweepRun& run);

struct PassVerdict {
  bool pass = false;
  std::vector<std::string> failed;  // criteria names ("require_status_ok" for the status)
};
// A metric by its dotted path ("depth_iae", "violations.depth"); NaN if
// absent, null or not a number.
double sweep_metric(const nlohmann::ordered_json& metrics, const std::string& path);

PassVerdict judge_run(const SweepPass& pass, const std::string& status,
                      const nlohmann::ordered_json& metrics);

// "" if a runs.jsonl record is what the sweep draws for its index (draw,
// point, seed, controller and drawn parameters as make_sweep_run gives
// them, pass and failed as judge_run gives them for its status and
// metrics); otherwise what differs. A record of an index outside the
// sweep is not checked.
std::string check_sweep_record(const Sweep& sw, const nlohmann::ordered_json& record);

// Throws ScenarioError naming the file and the first input whose content
// differs between the recorded sweep (a results directory's sweep.yaml)
// and the current one.
void check_sweep_inputs(const Sweep& recorded, const Sweep& current, const std::string& dir);

// The runs.jsonl object of a finished run: index, draw, point, seed,
// controller, parameters, status, pass, failed, metrics (the summary
// without wall-clock fields, so that it is reproducible).
nlohmann::ordered_json sweep_record(const Sweep& sw, const SweepRun& run,
                                    const RunOutcome& outcome);
// The same for a run that could not be built or threw ("error: ...").
nlohmann::ordered_json sweep_error_record(const Sweep& sw, const SweepRun& run,
                                          const std::string& error);

// ---------------------------------------------------------------- files

// Records by run index.
using SweepRecords = std::map<long, nlohmann::ordered_json>;

struct RunsFile {
  SweepRecords records;
  std::vector<std::string> lines;  // the valid lines as read (file order, no newline)
  std::map<long, long> line_of;    // run index -> its line number in the file (1-based)
  bool dropped_tail = false;       // the last line was incomplete or not JSON
};

// Reads runs.jsonl. A missing file is empty. An incomplete or unparsable
// last line is dropped (an interrupted write); a bad line elsewhere, a line
// without an index, or one index twice with different content throws
// ScenarioError naming the file and line.
RunsFile read_runs_jsonl(const std::string& path);

// Writes records sorted by index, one JSON object per line (atomically:
// a temporary file renamed over path).
void write_runs_jsonl(const SweepRecords& records, const std::string& path);

// What a results directory reports about the invocation that wrote it.
struct SweepInvocation {
  double wall_time_s = 0;
  long executed = 0;  // runs executed by this invocation
  int jobs = 0;
  std::string shard;  // "I/N" or ""
};

// summary.csv (one row per record, by index), summary.json and
// figures/*.png of the records, in dir. Returns false with *error if a
// figure failed (the tables are written anyway).
bool write_sweep_results(const Sweep& sw, const SweepRecords& records, const std::string& dir,
                         const SweepInvocation& inv, std::string* error);

// Spearman's rank correlation of x and y (Pearson's on their ranks, ties
// taking their mean rank); NaN if fewer than 3 pairs or either is constant.
// +inf values rank last (a run that lost the vehicle ranks worst).
double spearman(const std::vector<double>& x, const std::vector<double>& y);

// The summary.json object (also returned for printing). by_controller.C.
// sensitivity maps each drawn numeric key to its Spearman correlation with
// depth_rmse_settled over C's runs (a run without that metric counts as
// the worst), largest magnitude first.
nlohmann::ordered_json sweep_summary(const Sweep& sw, const SweepRecords& records,
                                     const SweepInvocation& inv);

// ---------------------------------------------------------------- execution

struct SweepOptions {
  int jobs = 1;
  int shard_index = 1;  // 1-based: runs index % shard_count == shard_index - 1
  int shard_count = 1;
  std::string out_dir;  // results directory (created)
  bool quiet = false;   // no progress bar
};

struct SweepOutcome {
  long shard_runs = 0;  // runs in this shard
  long resumed = 0;     // found in runs.jsonl
  long executed = 0;    // run now
  long retried = 0;     // error records found in runs.jsonl and run again
  long errors = 0;      // records in the directory with an "error: ..." status (a run that
                        // threw), after this invocation: not only this invocation's
  // merge_sweeps only: the sweep's indices no input holds, those recorded
  // with an "error: ..." status, and the N of the inputs' --shard I/N when
  // they agree (else 0)
  std::vector<long> missing;
  std::vector<long> error_runs;
  int shard_count = 0;
  SweepRecords records;  // everything in the directory after the sweep
  nlohmann::ordered_json summary;
  double wall_time_s = 0;
  std::string figure_error;
  bool interrupted = false;  // SIGINT/SIGTERM stopped it (interrupt.h): runs.jsonl holds the
                             // runs that finished; the abandoned ones run on resume
};

// Runs the sweep's missing runs of the shard on opt.jobs threads into
// opt.out_dir: sweep.yaml, runs.jsonl (appended and flushed per run, in
// completion order), then summary.csv, summary.json and figures of all the
// directory's records. Holds the directory's lock (sweep_lock.h) while it
// writes. Resumes a directory of the same sweep (fingerprint), running
// again the shard's runs recorded with an "error: ..." status (their
// records are taken out of runs.jsonl first);
// throws ScenarioError for a directory of another sweep, a bad shard or
// job count, or a run whose scenario does not validate or build (checked
// before any run starts).
SweepOutcome run_sweep(const Sweep& sw, const SweepOptions& opt);

// Combines result directories of one sweep (same fingerprint) into out_dir:
// sweep.yaml, runs.jsonl sorted by index, summary.csv, summary.json,
// figures. Throws ScenarioError for directories of different sweeps, an
// index present twice with different content, or an out_dir holding runs
// that are not among the inputs. Indices of the sweep (0 to total_runs()
// of the sweep with the most draws) that no input holds are not an error
// here: they are in SweepOutcome::missing (the files are written with the
// runs present), for the caller to report.
SweepOutcome merge_sweeps(const std::vector<std::string>& dirs, const std::string& out_dir);

}  // namespace auvdive
