// Progress of a long run or sweep on stderr, silent when quiet.
//
// On a terminal: a one-line bar, redrawn at most ten times a second.
// Elsewhere (a pipe, a log file, a batch job): one plain line every
// `line_interval` of wall time (10 s by default), so a long run still shows
// it is alive and how far it is, without flooding the log of short runs
// (a run that ends within the first interval prints nothing).
#pragma once

#include <chrono>
#include <cstdio>
#include <string>

namespace auvdive {

class ProgressBar {
 public:
  ProgressBar(std::string label, double total, bool quiet);
  // The same on `stream` (terminal or not, as isatty says) with the given
  // interval between plain lines.
  ProgressBar(std::string label, double total, bool quiet, std::FILE* stream,
              std::chrono::milliseconds line_interval);
  ~ProgressBar();
  // Sets the progress (in the units of total) and an optional suffix.
  void update(double done, const std::string& suffix = "");
  // Draws the final state and ends the line (a terminal only).
  void finish(const std::string& suffix = "");
  bool active() const { return active_; }

 private:
  void draw(double done, const std::string& suffix);
  std::string label_;
  double total_;
  std::FILE* stream_;
  bool active_;
  bool terminal_;
  std::chrono::milliseconds line_interval_;
  bool finished_ = false;
  std::chrono::steady_clock::time_point start_, last_;
};

}  // namespace auvdive
