// Figures as PNG files (PLplot, cairo driver): stacked panels of lines
// against a shared x axis. PLplot keeps global state, so figures are drawn
// one at a time behind a process-wide lock; call from any thread.
#pragma once

#include <string>
#include <vector>

namespace auvdive::report {

struct Series {
  std::string label;
  std::vector<double> x;
  std::vector<double> y;
  int color = -1;  // index into the palette; -1 = next colour
  bool dashed = false;
  bool points = false;  // draw markers instead of a line (scatter)
};

struct Panel {
  std::string title;
  std::string ylabel;
  std::vector<Series> series;
  // Optional horizontal guide lines (limits), drawn dotted grey.
  std::vector<double> guides;
  bool log_y = false;
};

struct Figure {
  std::string title;
  std::string xlabel = "time [s]";
  std::vector<Panel> panels;
  int width = 1200;
  int height = 0;   // 0: 300 px per panel, at least 450
  int columns = 1;  // panels laid out in this many columns
};

// Writes the figure; returns false and sets *error (naming path and the
// reason) on failure. Never ends the process: PLplot draws into a private
// scratch file, which is checked and copied to path with checked writes.
bool write_png(const Figure& fig, const std::string& path, std::string* error);

// The PNG file of the figure, drawn by PLplot in a scratch directory.
// Throws std::runtime_error when PLplot did not produce a whole PNG.
std::string draw_png(const Figure& fig);

}  // namespace auvdive::report
