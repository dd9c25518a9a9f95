// trajectory.csv: the MuJoCo state of a run at the render frame rate, so a
// video can be made again without re-simulating.
//
// A run's trajectory.csv starts with the line "# scenario.yaml fnv1a64 H"
// (H: 16 hex digits of fnv1a64 over the run's scenario.yaml), so that a
// render can tell that the trajectory belongs to the scenario beside it.
// Columns, one header line then one row per recorded frame:
//
//   t, qpos_0 .. qpos_<nq-1>, depth, pitch, bow, stern, depth_ref, pitch_ref
//
// t is the simulation time of the row [s] (the first physics step at or
// after the frame time k / fps, so up to one step late). qpos is MuJoCo's
// generalized position as is (z-up world). The last six columns are in
// SNAME and radians: depth down +, pitch nose-up +, the elevator angles
// bow and stern, and the references at t.
#pragma once

#include <string>
#include <vector>

#include "src/report/output_file.h"

namespace auvdive {

// Records rows of trajectory.csv. The run loop calls write() whenever
// due(t) says the next frame time is reached (at t = 0 for the first frame
// and after each physics step), then flush() (or lets the destructor) at
// the end.
class TrajectoryWriter {
 public:
  // Opens (truncates) `path` and writes the header, after the fingerprint
  // line of scenario_yaml unless it is empty. Throws std::invalid_argument
  // for fps <= 0 or nq < 0 and OutputError (a std::runtime_error) naming
  // the file when it cannot be opened.
  TrajectoryWriter(const std::string& path, double fps, int nq,
                   const std::string& scenario_yaml = "");
  ~TrajectoryWriter();
  TrajectoryWriter(const TrajectoryWriter&) = delete;
  TrajectoryWriter& operator=(const TrajectoryWriter&) = delete;

  // True when t has reached the next frame time (frame k at k / fps).
  bool due(double t) const;
  // Writes one row (qpos has nq entries) and advances the next frame time
  // past t, so a late call never produces a burst of rows.
  void write(double t, const double* qpos, double depth, double pitch, double bow, double stern,
             double depth_ref, double pitch_ref);
  // Flushes the file; throws OutputError naming it on a write error (a
  // write error is kept, and later rows are skipped).
  void flush();
  // Flushes and closes the file; throws OutputError on any error.
  void close();

  int rows() const { return rows_; }
  double fps() const { return fps_; }

 private:
  std::string path_;
  OutputFile file_;
  double fps_;
  int nq_;
  long next_frame_ = 0;  // index k of the next frame time k / fps
  int rows_ = 0;
  std::string line_;  // reused row buffer
};

// A trajectory.csv read back: one entry per row in every vector.
struct Trajectory {
  std::string scenario_fingerprint;  // from the first line; "" if it has none
  std::vector<double> t;
  std::vector<std::vector<double>> qpos;
  std::vector<double> depth, pitch, bow, stern, depth_ref, pitch_ref;

  int rows() const { return static_cast<int>(t.size()); }
  int nq() const { return qpos.empty() ? 0 : static_cast<int>(qpos.front().size()); }
};

// Reads trajectory.csv. Throws std::runtime_error naming the file (and the
// line) when it cannot be opened, the header is not the expected one, a
// row has the wrong number of fields or a field that is not a number, or
// the times do not increase.
Trajectory read_trajectory(const std::string& path);

// The fingerprint of a scenario.yaml text as trajectory.csv records it.
std::string scenario_fingerprint(const std::string& scenario_yaml);

// Throws std::invalid_argument naming both files when the trajectory.csv of
// a run directory records another scenario than its scenario.yaml (a
// trajectory without a fingerprint line is accepted).
void check_trajectory_scenario(const std::string& trajectory_path,
                               const std::string& scenario_path);

}  // namespace auvdive
