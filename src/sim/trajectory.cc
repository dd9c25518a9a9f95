#include "src/sim/trajectory.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "src/sim/sweep.h"

namespace auvdive {
namespace {

constexpr const char* kTailColumns[] = {"depth", "pitch", "bow", "stern", "depth_ref", "pitch_ref"};
constexpr int kTailCount = 6;
constexpr const char* kFingerprintLine = "# scenario.yaml fnv1a64 ";

// Frame times are compared with a small slack so that t = k / fps computed
// by adding steps of dt still counts as reaching frame k.
constexpr double kTimeSlack = 1e-9;

void append_number(std::string* line, double v) {
  char buf[32];
  const int n = std::snprintf(buf, sizeof(buf), ",%.10g", v);
  line->append(buf, n);
}

// Splits one CSV line at commas (no quoting: every field is a number or a
// plain column name).
std::vector<std::string> split_fields(const std::string& line) {
  std::vector<std::string> out;
  std::string::size_type start = 0;
  while (true) {
    const auto comma = line.find(',', start);
    out.push_back(
        line.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return out;
}

}  // namespace

TrajectoryWriter::TrajectoryWriter(const std::string& path, double fps, int nq,
                                   const std::string& scenario_yaml)
    : path_(path), fps_(fps), nq_(nq) {
  if (!(fps > 0.0) || !std::isfinite(fps)) {
    throw std::invalid_argument("trajectory " + path + ": fps must be positive");
  }
  if (nq < 0) throw std::invalid_argument("trajectory " + path + ": nq must not be negative");
  file_.open(path);
  file_.check();
  if (!scenario_yaml.empty()) {
    file_.write(std::string(kFingerprintLine) + scenario_fingerprint(scenario_yaml) + "\n");
  }

  // header: t, qpos_i..., the SNAME columns
  std::string header = "t";
  for (int i = 0; i < nq; ++i) header += ",qpos_" + std::to_string(i);
  for (const char* c : kTailColumns) header += std::string(",") + c;
  header += '\n';
  file_.write(header);
}

TrajectoryWriter::~TrajectoryWriter() = default;

bool TrajectoryWriter::due(double t) const {
  return t >= static_cast<double>(next_frame_) / fps_ - kTimeSlack;
}

void TrajectoryWriter::write(double t, const double* qpos, double depth, double pitch, double bow,
                             double stern, double depth_ref, double pitch_ref) {
  // the row
  line_.clear();
  char buf[32];
  line_.append(buf, std::snprintf(buf, sizeof(buf), "%.10g", t));
  for (int i = 0; i < nq_; ++i) append_number(&line_, qpos[i]);
  for (double v : {depth, pitch, bow, stern, depth_ref, pitch_ref}) append_number(&line_, v);
  line_ += '\n';
  file_.write(line_);
  ++rows_;

  // next frame time: the first k / fps after t
  const long k_at_t = static_cast<long>(std::floor(t * fps_ + kTimeSlack * fps_));
  next_frame_ = std::max(next_frame_ + 1, k_at_t + 1);
}

void TrajectoryWriter::flush() {
  file_.flush();
  file_.check();
}

void TrajectoryWriter::close() {
  file_.close();
}

Trajectory read_trajectory(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open the trajectory file");

  // header: t, qpos_0.., and the six SNAME columns in order
  std::string line;
  Trajectory tr;
  int header_line = 1;
  if (!std::getline(in, line)) throw std::runtime_error(path + ":1: empty file, expected a header");
  if (line.compare(0, std::strlen(kFingerprintLine), kFingerprintLine) == 0) {
    tr.scenario_fingerprint = line.substr(std::strlen(kFingerprintLine));
    ++header_line;
    if (!std::getline(in, line)) {
      throw std::runtime_error(path + ":2: no header after the fingerprint line");
    }
  }
  if (!line.empty() && line.back() == '\r') line.pop_back();
  const std::vector<std::string> header = split_fields(line);
  const int ncol = static_cast<int>(header.size());
  const int nq = ncol - 1 - kTailCount;
  bool header_ok = nq >= 0 && header[0] == "t";
  for (int i = 0; header_ok && i < nq; ++i)
    header_ok = header[1 + i] == "qpos_" + std::to_string(i);
  for (int i = 0; header_ok && i < kTailCount; ++i)
    header_ok = header[1 + nq + i] == kTailColumns[i];
  if (!header_ok) {
    throw std::runtime_error(path + ":" + std::to_string(header_line) +
                             ": expected the header t,qpos_0,...,qpos_<nq-1>,depth,pitch,bow,"
                             "stern,depth_ref,pitch_ref");
  }

  // rows
  std::vector<double> row(ncol);
  for (int lineno = header_line + 1; std::getline(in, line); ++lineno) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    const std::vector<std::string> fields = split_fields(line);
    const std::string where = path + ":" + std::to_string(lineno) + ": ";
    if (static_cast<int>(fields.size()) != ncol) {
      throw std::runtime_error(where + "expected " + std::to_string(ncol) + " fields, found " +
                               std::to_string(fields.size()));
    }
    for (int c = 0; c < ncol; ++c) {
      const char* s = fields[c].c_str();
      char* end = nullptr;
      errno = 0;
      row[c] = std::strtod(s, &end);
      if (fields[c].empty() || end == s || *end != '\0' || !std::isfinite(row[c])) {
        throw std::runtime_error(where + "column " + header[c] + ": '" + fields[c] +
                                 "' is not a finite number");
      }
    }
    if (!tr.t.empty() && !(row[0] > tr.t.back())) {
      throw std::runtime_error(where + "t = " + fields[0] + " does not increase");
    }
    tr.t.push_back(row[0]);
    tr.qpos.emplace_back(row.begin() + 1, row.begin() + 1 + nq);
    std::vector<double>* tail[kTailCount] = {&tr.depth, &tr.pitch,     &tr.bow,
                                             &tr.stern, &tr.depth_ref, &tr.pitch_ref};
    for (int i = 0; i < kTailCount; ++i) tail[i]->push_back(row[1 + nq + i]);
  }
  if (tr.t.empty()) throw std::runtime_error(path + ": no rows after the header");
  return tr;
}

std::string scenario_fingerprint(const std::string& scenario_yaml) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%016llx",
                static_cast<unsigned long long>(fnv1a64(scenario_yaml)));
  return buf;
}

void check_trajectory_scenario(const std::string& trajectory_path,
                               const std::string& scenario_path) {
  std::ifstream tin(trajectory_path, std::ios::binary);
  std::string first;
  std::getline(tin, first);
  if (first.compare(0, std::strlen(kFingerprintLine), kFingerprintLine) != 0) return;
  const std::string recorded = first.substr(std::strlen(kFingerprintLine));
  std::ifstream sin(scenario_path, std::ios::binary);
  std::stringstream ss;
  ss << sin.rdbuf();
  const std::string actual = scenario_fingerprint(ss.str());
  if (recorded != actual) {
    throw std::invalid_argument(trajectory_path + " was recorded for another scenario than " +
                                scenario_path + " (fingerprint " + recorded + ", the file's " +
                                actual + "): run the scenario again to record its trajectory");
  }
}

}  // namespace auvdive
