// A one-line progress bar on a terminal (stderr), redrawn at most ten
// times a second; silent when quiet or when stderr is not a terminal.
#pragma once

#include <chrono>
#include <string>

namespace auvdive {

class ProgressBar {
 public:
  ProgressBar(std::string label, double total, bool quiet);
  ~ProgressBar();
  // Sets the progress (in the units of total) and an optional suffix.
  void update(double done, const std::string& suffix = "");
  // Draws the final state and ends the line.
  void finish(const std::string& suffix = "");
  bool active() const { return active_; }

 private:
  void draw(double done, const std::string& suffix);
  std::string label_;
  double total_;
  bool active_;
  bool finished_ = false;
  std::chrono::steady_clock::time_point start_, last_;
};

}  // namespace auvdive
