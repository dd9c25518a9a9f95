// Sweeps that must not lose or mix runs: the directory lock, error records
// retried on resume, records checked against the draws, the content of the
// model file in the fingerprint, directories in place of files.
#include <fcntl.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/file.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "src/sim/sweep.h"
#include "tests/app/cli_test.h"

namespace auvdive {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using testing::read_file;
using testing::run_auvdive;
using testing::temp_dir;

const std::string kSweep = "tests/sweep/paper_sweep.yaml";             // 2 controllers x 3 draws
const std::string kSmall = kSweep + " --quiet --jobs 2 --set runs=1";  // runs 0 (pid), 1 (pc-nmol)

std::string quoted(const fs::path& p) {
  return "'" + p.string() + "'";
}

std::vector<std::string> lines_of(const fs::path& file) {
  std::vector<std::string> out;
  std::istringstream in(read_file(file));
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

void write_lines(const fs::path& file, const std::vector<std::string>& lines) {
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  for (const std::string& l : lines) out << l << "\n";
}

// A finished two-run sweep directory.
fs::path finished_sweep(const std::string& name) {
  const fs::path dir = temp_dir(name);
  const auto r = run_auvdive("sweep " + kSmall + " --out " + quoted(dir));
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(lines_of(dir / "runs.jsonl").size(), 2u);
  return dir;
}

// The line of runs.jsonl for a run index, made into its error record.
std::string as_error_record(const std::string& line) {
  auto j = nlohmann::ordered_json::parse(line);
  j["status"] = "error: the model file was briefly missing";
  j["pass"] = false;
  j["failed"] = {"require_status_ok"};
  j["metrics"] = nlohmann::ordered_json::object();
  return j.dump();
}

TEST(SweepLock, ASecondWriterIsRefusedWithTheHolderNamed) {
  const fs::path dir = temp_dir("sweep-locked");
  const int fd = ::open((dir / "sweep.lock").c_str(), O_RDWR | O_CREAT, 0666);
  ASSERT_GE(fd, 0);
  ASSERT_EQ(::flock(fd, LOCK_EX | LOCK_NB), 0);
  const std::string holder = "pid 4242 on testhost since now: auvdive sweep the-other-one\n";
  ASSERT_EQ(::write(fd, holder.data(), holder.size()), static_cast<ssize_t>(holder.size()));

  const auto r = run_auvdive("sweep " + kSmall + " --out " + quoted(dir));
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr("pid 4242 on testhost"));
  EXPECT_THAT(r.output, HasSubstr("auvdive sweep the-other-one"));
  EXPECT_FALSE(fs::exists(dir / "runs.jsonl"));  // nothing run, nothing written

  // merge into the directory is refused the same way
  const fs::path other = finished_sweep("sweep-lock-other");
  const auto m = run_auvdive("merge " + quoted(other) + " --quiet --out " + quoted(dir));
  EXPECT_EQ(m.status, 2) << m.output;
  EXPECT_THAT(m.output, HasSubstr("pid 4242"));

  // released, the same command runs, and the lock file names the sweep
  ::close(fd);
  const auto ok = run_auvdive("sweep " + kSmall + " --out " + quoted(dir));
  EXPECT_EQ(ok.status, 0) << ok.output;
  EXPECT_THAT(read_file(dir / "sweep.lock"), HasSubstr("sweep tests/sweep/paper_sweep.yaml"));
  fs::remove_all(dir);
  fs::remove_all(other);
}

TEST(SweepResume, ErrorRecordsAreRunAgain) {
  const fs::path dir = finished_sweep("sweep-retry");
  const std::vector<std::string> good = lines_of(dir / "runs.jsonl");
  // run 1 failed for a passing reason
  std::vector<std::string> lines = good;
  for (std::string& l : lines) {
    if (nlohmann::json::parse(l)["index"] == 1) l = as_error_record(l);
  }
  write_lines(dir / "runs.jsonl", lines);

  const auto r = run_auvdive("sweep " + kSmall + " --out " + quoted(dir));
  EXPECT_EQ(r.status, 0) << r.output;
  // the error record was replaced by the run's real one: the same lines as
  // the sweep that never failed (one line per index)
  std::vector<std::string> now = lines_of(dir / "runs.jsonl");
  std::vector<std::string> expected = good;
  std::sort(now.begin(), now.end());
  std::sort(expected.begin(), expected.end());
  EXPECT_EQ(now, expected);
  EXPECT_EQ(nlohmann::json::parse(read_file(dir / "summary.json"))["errors"], 0);
  fs::remove_all(dir);
}

TEST(SweepResume, TheExitStatusCountsTheErrorsOfTheWholeDirectory) {
  const fs::path dir = finished_sweep("sweep-dir-errors");
  // an error record of run 1, which shard 1/2 (even indices) does not run
  std::vector<std::string> lines = lines_of(dir / "runs.jsonl");
  for (std::string& l : lines) {
    if (nlohmann::json::parse(l)["index"] == 1) l = as_error_record(l);
  }
  write_lines(dir / "runs.jsonl", lines);
  const auto r = run_auvdive("sweep " + kSmall + " --shard 1/2 --out " + quoted(dir));
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_THAT(r.output, HasSubstr("1 runs could not be run"));
  fs::remove_all(dir);
}

TEST(SweepResume, AlteredRecordsAreRefusedNamingTheLine) {
  const fs::path dir = finished_sweep("sweep-altered");
  const std::vector<std::string> good = lines_of(dir / "runs.jsonl");
  struct Case {
    const char* what;
    void (*alter)(nlohmann::ordered_json&);
    const char* expected;
  };
  const Case cases[] = {
      {"a drawn value",
       [](nlohmann::ordered_json& j) { j["parameters"]["sensors.depth_noise_std"] = 0.5; },
       "'parameters'"},
      {"a renamed key",
       [](nlohmann::ordered_json& j) {
         auto& p = j["parameters"];
         p["sensors.depth_noise"] = p["sensors.depth_noise_std"];
         p.erase("sensors.depth_noise_std");
       },
       "'parameters'"},
      {"the seed", [](nlohmann::ordered_json& j) { j["seed"] = 12345; }, "'seed'"},
      {"the pass flag", [](nlohmann::ordered_json& j) { j["pass"] = !j["pass"].get<bool>(); },
       "'pass'"},
  };
  for (const Case& c : cases) {
    std::vector<std::string> lines = good;
    auto j = nlohmann::ordered_json::parse(lines[1]);
    c.alter(j);
    lines[1] = j.dump();
    write_lines(dir / "runs.jsonl", lines);
    const auto r = run_auvdive("sweep " + kSmall + " --set runs=2 --out " + quoted(dir));
    EXPECT_EQ(r.status, 2) << c.what << ": " << r.output;
    EXPECT_THAT(r.output, HasSubstr("runs.jsonl: line 2: ")) << c.what;
    EXPECT_THAT(r.output, HasSubstr(c.expected)) << c.what;
    EXPECT_EQ(lines_of(dir / "runs.jsonl").size(), 2u) << c.what;  // nothing run
  }
  fs::remove_all(dir);
}

TEST(SweepInputs, ADirectoryAsTheBaseIsBadInput) {
  const fs::path dir = temp_dir("sweep-dir-base");
  fs::create_directory(dir / "base.yaml");
  std::ofstream(dir / "sweep.yaml") << "base: base.yaml\nruns: 1\n";
  const auto r =
      run_auvdive("sweep " + quoted(dir / "sweep.yaml") + " --quiet --out " + quoted(dir / "out"));
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr("base.yaml is a directory"));
  // the sweep file itself a directory
  const auto s =
      run_auvdive("sweep " + quoted(dir / "base.yaml") + " --quiet --out " + quoted(dir / "out"));
  EXPECT_EQ(s.status, 2) << s.output;
  EXPECT_THAT(s.output, HasSubstr("is a directory"));
  fs::remove_all(dir);
}

TEST(SweepInputs, MergeOfADirectoryWhoseRunsFileIsADirectoryIsBadInput) {
  const fs::path dir = finished_sweep("sweep-runs-dir");
  fs::remove(dir / "runs.jsonl");
  fs::create_directory(dir / "runs.jsonl");
  const auto r = run_auvdive("merge " + quoted(dir) + " --quiet --out " + quoted(dir / "m"));
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr((dir / "runs.jsonl").string() + ": not a regular file"));
  fs::remove_all(dir);
}

TEST(SweepInputs, ABadSweepNameDoesNotLeaveRenders) {
  for (const char* name : {"'../../escaped'", "'..'", "''"}) {
    const auto r = run_auvdive("sweep " + kSweep + " --quiet --set runs=1 --set name=" + name);
    EXPECT_EQ(r.status, 2) << name << ": " << r.output;
    EXPECT_THAT(r.output, HasSubstr("name")) << name;
  }
  EXPECT_FALSE(fs::exists(fs::path(AUVDIVE_SOURCE_DIR).parent_path() / "escaped"));
}

// A MuJoCo sweep whose model is a copy in a temporary directory.
struct ModelSweep {
  fs::path dir, model, sweep;
};

ModelSweep model_sweep(const std::string& name) {
  ModelSweep m;
  m.dir = temp_dir(name);
  m.model = m.dir / "vehicle.xml";
  fs::copy_file(fs::path(AUVDIVE_SOURCE_DIR) / "models" / "dolphin_mk2.xml", m.model);
  std::ofstream(m.dir / "base.yaml")
      << "name: model_sweep\nduration: 0.3\nplant:\n  type: mujoco\n  model: vehicle.xml\n"
         "controller:\n  type: pid\nobserver:\n  type: truth\n";
  m.sweep = m.dir / "sweep.yaml";
  std::ofstream(m.sweep) << "base: base.yaml\nruns: 1\nseed: 3\n";
  return m;
}

TEST(SweepInputs, TheFingerprintCoversTheModelFileContent) {
  const ModelSweep m = model_sweep("sweep-model-unit");
  const Sweep a = load_sweep(m.sweep.string());
  ASSERT_EQ(a.inputs.count("vehicle.xml"), 1u);
  // a sweep.yaml read back keeps the recorded content, whatever the file holds now
  std::ofstream(m.model, std::ios::app) << "<!-- another vehicle -->\n";
  const Sweep recorded = parse_sweep(a.canonical_yaml(), (m.dir / "out" / "sweep.yaml").string());
  EXPECT_EQ(recorded.fingerprint(), a.fingerprint());
  const Sweep b = load_sweep(m.sweep.string());
  EXPECT_NE(b.fingerprint(), a.fingerprint());
  EXPECT_NE(b.inputs.at("vehicle.xml"), a.inputs.at("vehicle.xml"));
  EXPECT_THROW(check_sweep_inputs(recorded, b, "out"), ScenarioError);
  EXPECT_NO_THROW(check_sweep_inputs(recorded, a, "out"));
  fs::remove_all(m.dir);
}

TEST(SweepInputs, ResumingAfterTheModelChangedIsRefusedNamingIt) {
  const ModelSweep m = model_sweep("sweep-model-cli");
  const fs::path out = m.dir / "out";
  const auto first = run_auvdive("sweep " + quoted(m.sweep) + " --quiet --out " + quoted(out));
  ASSERT_EQ(first.status, 0) << first.output;
  std::ofstream(m.model, std::ios::app) << "<!-- another vehicle -->\n";
  const auto r =
      run_auvdive("sweep " + quoted(m.sweep) + " --quiet --set runs=2 --out " + quoted(out));
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr(m.model.string()));
  EXPECT_THAT(r.output, HasSubstr("changed"));
  EXPECT_EQ(lines_of(out / "runs.jsonl").size(), 1u);
  fs::remove_all(m.dir);
}

}  // namespace
}  // namespace auvdive
