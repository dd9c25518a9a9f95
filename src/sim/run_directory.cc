#include "src/sim/run_directory.h"

#include <filesystem>

#include "src/report/output_file.h"
#include "src/sim/scenario.h"

namespace auvdive {

namespace fs = std::filesystem;

namespace {

// What a new run does not necessarily write again: the files it writes
// (scenario.yaml, log.csv, timing.csv, summary.json) are replaced, the
// others are removed.
const std::vector<std::string>& stale_outputs() {
  static const std::vector<std::string> names = {"trajectory.csv", "figures", "frames",
                                                 "video.mp4"};
  return names;
}

}  // namespace

bool is_run_directory(const std::string& dir) {
  std::error_code ec;
  const fs::path d(dir);
  auto present = [&](const char* name) { return fs::exists(fs::symlink_status(d / name, ec)); };
  return present("scenario.yaml") && (present("log.csv") || present("summary.json"));
}

void prepare_run_directory(const std::string& dir) {
  std::error_code ec;
  const auto st = fs::status(dir, ec);
  if (!fs::exists(st)) {
    create_output_directory(dir);
    return;
  }
  if (!fs::is_directory(st)) {
    throw ScenarioError(dir + ": the run directory is a file, not a directory");
  }
  if (fs::is_empty(dir, ec)) return;
  if (!is_run_directory(dir)) {
    throw ScenarioError(dir +
                        ": not empty and not a run directory (no scenario.yaml with log.csv or "
                        "summary.json); choose another --out or empty it");
  }
  for (const std::string& name : stale_outputs()) {
    const fs::path p = fs::path(dir) / name;
    fs::remove_all(p, ec);
    if (ec) {
      throw OutputError(p.string() + ": cannot remove the earlier run's output: " + ec.message());
    }
  }
}

std::string default_output_directory(const std::string& source, const std::string& name,
                                     const std::string& prefix) {
  const bool one_component = !name.empty() && name != "." && name != ".." &&
                             name.find('/') == std::string::npos &&
                             name.find('\0') == std::string::npos;
  if (!one_component) {
    throw ScenarioError(source + ": name: '" + name +
                        "' cannot name a directory in renders/ (the default output directory "
                        "renders/" +
                        prefix +
                        "<name>): use one directory name without '/', not '.' or "
                        "'..', or give --out");
  }
  return "renders/" + prefix + name;
}

}  // namespace auvdive
