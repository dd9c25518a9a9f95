// Run directories: what makes a directory one, and making it ready for a
// new run.
//
// A run directory holds scenario.yaml and at least one of log.csv and
// summary.json (a run killed before its end has no summary.json). Its
// outputs are the files of src/sim/run.h plus the renderer's frames/ and
// video.mp4.
#pragma once

#include <string>
#include <vector>

namespace auvdive {

// True if dir is a run directory (see the header).
bool is_run_directory(const std::string& dir);

// Makes dir ready for a new run: creates it if it is missing, removes the
// outputs of an earlier run if it is a run directory (so that no stale
// trajectory.csv, figure or video stays beside the new run: trajectory.csv,
// figures/, frames/ and video.mp4 are removed, the files every run writes
// are replaced by the run). Throws
// ScenarioError for a path that is not a directory or a non-empty
// directory that is not a run directory, OutputError when it cannot be
// created or cleared.
void prepare_run_directory(const std::string& dir);

// The default output directory renders/<prefix><name> of a run, sweep or
// waves command. The name comes from the file's `name` key (or its file
// name): it must be one directory name, so that the directory stays in
// renders/. Throws ScenarioError naming source and the key `name` for an
// empty name, ".", "..", or a name holding '/' or a NUL.
std::string default_output_directory(const std::string& source, const std::string& name,
                                     const std::string& prefix = "");

}  // namespace auvdive
