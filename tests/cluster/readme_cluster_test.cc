// README's cluster lines, run as they are written: the Slurm job array on a
// one-node cluster of scripts/slurm-local, the GNU parallel line with this
// machine (`:`) as the only login, and the merge after each; the merged
// result must be the same sweep run locally by `auvdive sweep`.
//
// The lines come from README.md (the block between the "cluster lines"
// markers), so README and the tests cannot drift apart. Only the block's
// first line, which names the sweep and the counts, is replaced by this
// test's (a 16-run sweep of 20 s paper-plant runs in 4 shards). The lines
// run in a scratch directory whose `build` links to this build tree.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "tests/app/cli_test.h"

namespace auvdive {
namespace {

namespace fs = std::filesystem;
using testing::read_file;
using testing::run_auvdive;
using testing::temp_dir;

const fs::path kSource = AUVDIVE_SOURCE_DIR;
const std::string kSweep = "tests/cluster/cluster_sweep.yaml";  // 8 draws x 2 controllers
constexpr int kShards = 4;

std::string quoted(const fs::path& p) {
  return "'" + p.string() + "'";
}

// The commands of README's cluster block: lines between the markers, without
// the code block's indentation; a comment line or a blank line ends a
// command, a trailing backslash continues it (kept as written).
std::vector<std::string> readme_cluster_commands() {
  std::istringstream in(read_file(kSource / "README.md"));
  std::vector<std::string> commands;
  std::string line, current;
  bool inside = false;
  auto finish = [&] {
    if (!current.empty()) commands.push_back(current);
    current.clear();
  };
  while (std::getline(in, line)) {
    if (line.rfind("<!-- cluster lines", 0) == 0) {
      inside = true;
      continue;
    }
    if (line.rfind("<!-- end of the cluster lines", 0) == 0) break;
    if (!inside) continue;
    if (line.rfind("    ", 0) == 0) line = line.substr(4);
    if (line.empty() || line[0] == '#') {
      finish();
      continue;
    }
    current += (current.empty() ? "" : "\n") + line;
    if (line.back() != '\\') finish();
  }
  finish();
  return commands;
}

struct ReadmeLines {
  std::string sbatch, parallel, merge;
};

// README's lines, checked to be the four this test knows.
ReadmeLines readme_lines() {
  const std::vector<std::string> c = readme_cluster_commands();
  ReadmeLines out;
  EXPECT_EQ(c.size(), 4u) << "README.md's cluster block: expected the variables line, sbatch, "
                             "parallel and merge";
  if (c.size() != 4) return out;
  // the variables this test sets itself: a new one in README breaks the test
  EXPECT_TRUE(std::regex_match(c[0], std::regex(R"(sweep=\S+ shards=\d+ jobs=\d+)"))) << c[0];
  EXPECT_EQ(c[1].rfind("sbatch ", 0), 0u) << c[1];
  EXPECT_EQ(c[2].rfind("parallel ", 0), 0u) << c[2];
  EXPECT_EQ(c[3].rfind("build/auvdive merge ", 0), 0u) << c[3];
  out.sbatch = c[1];
  out.parallel = c[2];
  out.merge = c[3];
  return out;
}

// The first line of the block, with this test's sweep and counts.
std::string variables_line() {
  return "sweep=" + quoted(kSource / kSweep) + " shards=" + std::to_string(kShards) + " jobs=2";
}

struct Shell {
  int status = -1;
  std::string output;
};

// Runs `command` (a shell command line) in dir; stdout and stderr together.
Shell run_in(const fs::path& dir, const std::string& command) {
  Shell r;
  FILE* p = popen(("cd " + quoted(dir) + " && " + command + " 2>&1").c_str(), "r");
  if (!p) return r;
  char buf[4096];
  size_t n;
  while ((n = fread(buf, 1, sizeof buf, p)) > 0) r.output.append(buf, n);
  const int raw = pclose(p);
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  return r;
}

// A scratch directory where README's relative paths work: build/ is this
// build tree (sweeps/ is written here, not in the source tree).
fs::path scratch(const std::string& name) {
  const fs::path d = temp_dir(name);
  fs::create_directory_symlink(fs::path(AUVDIVE_BINARY).parent_path(), d / "build");
  return d;
}

// runs.jsonl's lines sorted by run index (a sweep appends them in the order
// the runs finish; merge writes them sorted).
std::string sorted_by_index(const fs::path& file) {
  std::map<long, std::string> by_index;
  std::istringstream in(read_file(file));
  for (std::string line; std::getline(in, line);) {
    by_index[nlohmann::json::parse(line)["index"].get<long>()] = line;
  }
  std::string out;
  for (const auto& [i, line] : by_index) out += line + "\n";
  return out;
}

// summary.json without what describes the invocation rather than the runs.
nlohmann::json runs_summary(const fs::path& dir) {
  auto j = nlohmann::json::parse(read_file(dir / "summary.json"));
  for (const char* k : {"wall_time_s", "executed", "jobs", "shard"}) j.erase(k);
  return j;
}

// The slurm-%A_%a.out files of the scratch directory (the tasks' output).
std::string task_logs(const fs::path& dir) {
  std::string out;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    if (name.rfind("slurm-", 0) == 0) out += "--- " + name + "\n" + read_file(e.path());
  }
  return out;
}

// The processes whose command line mentions text.
std::vector<std::string> processes_mentioning(const std::string& text) {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator("/proc")) {
    const std::string pid = e.path().filename().string();
    if (pid.find_first_not_of("0123456789") != std::string::npos) continue;
    std::string cmd = read_file(e.path() / "cmdline");
    for (char& c : cmd) c = c == '\0' ? ' ' : c;
    if (cmd.find(text) != std::string::npos) out.push_back(pid + ": " + cmd);
  }
  return out;
}

// The same sweep run locally, once per test program: what the clusters
// must reproduce.
class ClusterSweep : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    local_ = new fs::path(temp_dir("cluster-local"));
    const auto r = run_auvdive("sweep " + kSweep + " -q --jobs 2 --out " + quoted(*local_));
    ASSERT_EQ(r.status, 0) << r.output;
  }
  static void TearDownTestSuite() {
    fs::remove_all(*local_);
    delete local_;
  }
  // The merged result in dir equals the local sweep.
  static void expect_local_sweep(const fs::path& dir) {
    EXPECT_EQ(read_file(dir / "runs.jsonl"), sorted_by_index(*local_ / "runs.jsonl"));
    EXPECT_EQ(read_file(dir / "summary.csv"), read_file(*local_ / "summary.csv"));
    EXPECT_EQ(runs_summary(dir), runs_summary(*local_));
  }
  static fs::path* local_;
};
fs::path* ClusterSweep::local_ = nullptr;

// README's job array on a one-node cluster. First with task 4 cancelled
// before it starts (the node drained while the array is submitted): the
// merge names shard 4's runs and exits 1. Then README's line once more, as
// README says to: shards 1-3 resume with nothing to run, shard 4 runs, and
// the merge equals the local sweep.
TEST_F(ClusterSweep, SlurmJobArrayOfReadmeEqualsTheLocalSweep) {
  const ReadmeLines lines = readme_lines();
  ASSERT_FALSE(lines.sbatch.empty());
  const fs::path d = scratch("cluster-slurm");
  std::ofstream(d / "run.sh") << "set -u\n"
                              << variables_line() << "\n"
                              << "node=$(sinfo -h -N -o %N | head -n 1)\n"
                              << "scontrol update nodename=\"$node\" state=drain reason=test\n"
                              << "( " << lines.sbatch << " ) > first-submit.out 2>&1 &\n"
                              << "submit=$!\n"
                              << "job=\n"
                              << "while [ -z \"$job\" ] && kill -0 $submit; do sleep 0.2; "
                                 "job=$(squeue -h -r -o %F | head -n 1); done\n"
                              << "scancel \"${job}_4\"\n"
                              << "scontrol update nodename=\"$node\" state=resume\n"
                              << "wait $submit; echo $? > first-submit.status\n"
                              << "( " << lines.merge << " ) > first-merge.out 2>&1\n"
                              << "echo $? > first-merge.status\n"
                              << "mv sweeps/all first-all\n"
                              << lines.sbatch << " || exit 10\n"
                              << lines.merge << " || exit 11\n";
  const Shell r =
      run_in(d, quoted(kSource / "scripts/slurm-local") + " --timeout 420 -- bash run.sh");
  if (r.status == 77) {
    fs::remove_all(d);
    GTEST_SKIP() << r.output;
  }
  ASSERT_EQ(r.status, 0) << r.output << read_file(d / "first-submit.out") << task_logs(d);

  // the cancelled task: the merge names its runs (sbatch --wait of Slurm
  // 22.05 exits 0 for a task cancelled before it started, so the merge is
  // where it shows)
  EXPECT_EQ(read_file(d / "first-merge.status"), "1\n");
  const std::string merge_message = read_file(d / "first-merge.out");
  EXPECT_NE(merge_message.find("4 of 16 runs are missing: index 3, 7, 11, 15 (shard 4/4)"),
            std::string::npos)
      << merge_message;
  const auto partial = nlohmann::json::parse(read_file(d / "first-all/summary.json"));
  EXPECT_EQ(partial["completed"], 12);
  EXPECT_EQ(partial["missing"], 4);

  // the array's tasks each ran one shard; the merge is the local sweep
  for (int i = 1; i <= kShards; ++i) {
    const auto s = nlohmann::json::parse(
        read_file(d / "sweeps" / ("shard_" + std::to_string(i)) / "summary.json"));
    EXPECT_EQ(s["shard"], std::to_string(i) + "/" + std::to_string(kShards));
    EXPECT_EQ(s["completed"], 4);
  }
  expect_local_sweep(d / "sweeps/all");

  // nothing of the cluster outlives slurm-local
  std::smatch m;
  ASSERT_TRUE(std::regex_search(r.output, m, std::regex(R"(SLURM_CONF=(\S+)/slurm\.conf)")))
      << r.output;
  EXPECT_FALSE(fs::exists(m[1].str())) << m[1];
  EXPECT_EQ(processes_mentioning(m[1].str()), std::vector<std::string>{});
  fs::remove_all(d);
}

// README's GNU parallel line with nodes.txt holding `:` (this machine).
TEST_F(ClusterSweep, GnuParallelLineOfReadmeEqualsTheLocalSweep) {
  const ReadmeLines lines = readme_lines();
  ASSERT_FALSE(lines.parallel.empty());
  if (run_in(kSource, "command -v parallel").status != 0) {
    GTEST_SKIP() << "GNU parallel is not installed (bash scripts/setup installs it)";
  }
  const fs::path d = scratch("cluster-parallel");
  std::ofstream(d / "nodes.txt") << ":\n";
  std::ofstream(d / "run.sh") << "set -u\n"
                              << variables_line() << "\n"
                              << lines.parallel << " || exit 10\n"
                              << lines.merge << " || exit 11\n";
  const Shell r = run_in(d, "timeout 300 bash run.sh");
  ASSERT_EQ(r.status, 0) << r.output;
  for (int i = 1; i <= kShards; ++i) {
    const auto s = nlohmann::json::parse(
        read_file(d / "sweeps" / ("shard_" + std::to_string(i)) / "summary.json"));
    EXPECT_EQ(s["shard"], std::to_string(i) + "/" + std::to_string(kShards));
  }
  expect_local_sweep(d / "sweeps/all");
  fs::remove_all(d);
}

}  // namespace
}  // namespace auvdive
