#include "src/report/plot.h"

#include <plplot/plplot.h>
#include <stdlib.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <mutex>
#include <sstream>
#include <stdexcept>

#include "src/report/output_file.h"

namespace auvdive::report {
namespace {

std::mutex& plplot_lock() {
  static std::mutex m;
  return m;
}

// A palette that reads on white: index 0 is the background, 1 the axes.
constexpr int kPalette[][3] = {{255, 255, 255}, {40, 40, 40},   {31, 119, 180},  {214, 39, 40},
                               {44, 160, 44},   {255, 127, 14}, {148, 103, 189}, {140, 86, 75},
                               {227, 119, 194}, {23, 190, 207}, {188, 189, 34},  {127, 127, 127},
                               {160, 160, 160}, {225, 225, 225}};
constexpr int kFirstLine = 2;
constexpr int kLineColours = 10;
constexpr int kGuideColour = 12;
constexpr int kGridColour = 13;

struct Range {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -std::numeric_limits<double>::infinity();
  void add(double v) {
    if (std::isfinite(v)) {
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
  }
  void finish(bool pad) {
    if (!std::isfinite(lo)) {
      lo = 0.0;
      hi = 1.0;
    }
    if (hi - lo < 1e-12 * std::max(1.0, std::abs(hi))) {
      const double d = std::max(1e-3, 0.05 * std::abs(hi));
      lo -= d;
      hi += d;
    } else if (pad) {
      const double d = 0.05 * (hi - lo);
      lo -= d;
      hi += d;
    }
  }
};

// Draws one polyline, splitting it at non-finite values.
void draw_line(const std::vector<double>& x, const std::vector<double>& y, bool log_y) {
  std::vector<PLFLT> xs, ys;
  auto flush = [&] {
    if (xs.size() > 1) plline(static_cast<PLINT>(xs.size()), xs.data(), ys.data());
    xs.clear();
    ys.clear();
  };
  const size_t n = std::min(x.size(), y.size());
  for (size_t i = 0; i < n; ++i) {
    double v = y[i];
    if (log_y) v = v > 0 ? std::log10(v) : std::numeric_limits<double>::quiet_NaN();
    if (!std::isfinite(x[i]) || !std::isfinite(v)) {
      flush();
      continue;
    }
    xs.push_back(x[i]);
    ys.push_back(v);
  }
  flush();
}

void draw_points(const std::vector<double>& x, const std::vector<double>& y, bool log_y) {
  std::vector<PLFLT> xs, ys;
  for (size_t i = 0; i < std::min(x.size(), y.size()); ++i) {
    double v = y[i];
    if (log_y) v = v > 0 ? std::log10(v) : std::numeric_limits<double>::quiet_NaN();
    if (std::isfinite(x[i]) && std::isfinite(v)) {
      xs.push_back(x[i]);
      ys.push_back(v);
    }
  }
  if (xs.empty()) return;
  PLFLT def = 0, cur = 0;
  plgchr(&def, &cur);
  plschr(0.0, 2.2 * cur / def);  // the dot symbol at the axes' text size is hard to see
  plstring(static_cast<PLINT>(xs.size()), xs.data(), ys.data(), "#(210)");
  plschr(0.0, cur / def);
}

}  // namespace

bool write_png(const Figure& fig, const std::string& path, std::string* error) {
  if (fig.panels.empty()) {
    if (error) *error = "figure has no panels: " + path;
    return false;
  }
  // PLplot ends the process (plexit) when it cannot open its output file,
  // and does not check its writes: it draws into a file of its own in a
  // fresh private directory, and the figure is then copied to path with
  // every step checked, like any other output file.
  try {
    const auto parent = std::filesystem::path(path).parent_path();
    if (!parent.empty()) create_output_directory(parent.string());
    // open the destination first: a path that cannot be written costs no drawing
    OutputFile out(path);
    out.check();
    std::string png;
    try {
      png = draw_png(fig);
    } catch (const std::exception& e) {
      throw std::runtime_error(path + ": " + e.what());
    }
    out.write(png);
    out.close();
  } catch (const std::exception& e) {
    if (error) *error = e.what();
    return false;
  }
  return true;
}

namespace {

// A private directory for PLplot's file, removed with everything in it.
class ScratchDirectory {
 public:
  ScratchDirectory() {
    std::string tmpl = (std::filesystem::temp_directory_path() / "auvdive-plot-XXXXXX").string();
    if (!::mkdtemp(tmpl.data())) {
      throw std::runtime_error(
          tmpl + ": cannot create a scratch directory for a figure: " + std::strerror(errno));
    }
    path_ = tmpl;
  }
  ~ScratchDirectory() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

// The bytes of a file, if it is a whole PNG (signature and IEND chunk).
std::string read_whole_png(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string bytes = ss.str();
  static const std::string kSignature = "\x89PNG\r\n\x1a\n";
  static const std::string kEnd("IEND\xae\x42\x60\x82", 8);
  if (bytes.size() < kSignature.size() + kEnd.size() ||
      bytes.compare(0, kSignature.size(), kSignature) != 0 ||
      bytes.compare(bytes.size() - kEnd.size(), kEnd.size(), kEnd) != 0) {
    throw std::runtime_error("PLplot did not write a whole PNG file (is the disk full?)");
  }
  return bytes;
}

}  // namespace

std::string draw_png(const Figure& fig) {
  const ScratchDirectory scratch;
  const std::string path = scratch.path() + "/figure.png";
  {
    // the file PLplot will write exists and can be written before it opens it
    OutputFile probe(path);
    probe.close();
  }
  std::lock_guard<std::mutex> lock(plplot_lock());

  const int cols = std::max(1, fig.columns);
  const int rows = static_cast<int>((fig.panels.size() + cols - 1) / cols);
  const int height = fig.height > 0 ? fig.height : std::max(450, 300 * rows);
  const std::string geometry = std::to_string(fig.width) + "x" + std::to_string(height);

  plsstrm(0);
  plsdev("pngcairo");
  plsfnam(path.c_str());
  plsetopt("geometry", geometry.c_str());
  plscmap0n(16);
  for (int i = 0; i < static_cast<int>(std::size(kPalette)); ++i) {
    plscol0(i, kPalette[i][0], kPalette[i][1], kPalette[i][2]);
  }
  plssub(cols, rows);
  plinit();
  plfontld(1);

  for (size_t p = 0; p < fig.panels.size(); ++p) {
    const Panel& panel = fig.panels[p];
    pladv(0);
    plschr(0.0, 0.85);
    plvpor(0.08, 0.97, 0.14, 0.86);

    Range xr, yr;
    for (const Series& s : panel.series) {
      for (double v : s.x) xr.add(v);
      for (double v : s.y) yr.add(panel.log_y ? (v > 0 ? std::log10(v) : NAN) : v);
    }
    for (double g : panel.guides) yr.add(panel.log_y ? std::log10(g) : g);
    // scatter panels keep their extreme points off the frame
    const bool scatter = std::any_of(panel.series.begin(), panel.series.end(),
                                     [](const Series& s) { return s.points; });
    xr.finish(scatter);
    yr.finish(true);
    // a log panel (the benchmark's) keeps its top third for the legend
    if (panel.log_y) yr.hi += 0.5 * (yr.hi - yr.lo);
    plwind(xr.lo, xr.hi, yr.lo, yr.hi);
    // a light grid under a dark frame
    plcol0(kGridColour);
    plwidth(0.5);
    plbox("g", 0.0, 0, "g", 0.0, 0);
    plcol0(1);
    plwidth(1.0);
    plbox("bcnst", 0.0, 0, panel.log_y ? "bcnstvl" : "bcnstv", 0.0, 0);
    const std::string top = (p == 0 && !fig.title.empty())
                                ? fig.title + (panel.title.empty() ? "" : ": " + panel.title)
                                : panel.title;
    pllab(fig.xlabel.c_str(), panel.ylabel.c_str(), top.c_str());

    // limits first, underneath the data
    plcol0(kGuideColour);
    pllsty(3);
    for (double g : panel.guides) {
      const double v = panel.log_y ? std::log10(g) : g;
      PLFLT gx[2] = {xr.lo, xr.hi}, gy[2] = {v, v};
      plline(2, gx, gy);
    }

    std::vector<PLINT> opt, colors, styles, symcolors;
    std::vector<PLFLT> widths, symscales;
    std::vector<PLINT> symnumbers;
    std::vector<const char*> texts, symbols;
    int next = 0;
    for (const Series& s : panel.series) {
      const int c = s.color >= 0 ? kFirstLine + (s.color % kLineColours)
                                 : kFirstLine + (next++ % kLineColours);
      plcol0(c);
      pllsty(s.dashed ? 2 : 1);
      plwidth(1.6);
      if (s.points) {
        draw_points(s.x, s.y, panel.log_y);
      } else {
        draw_line(s.x, s.y, panel.log_y);
      }
      if (!s.label.empty()) {
        opt.push_back(s.points ? PL_LEGEND_SYMBOL : PL_LEGEND_LINE);
        colors.push_back(c);
        styles.push_back(s.dashed ? 2 : 1);
        widths.push_back(1.6);
        symcolors.push_back(c);
        symscales.push_back(1.0);
        symnumbers.push_back(1);
        texts.push_back(s.label.c_str());
        symbols.push_back("#(210)");
      }
    }
    pllsty(1);
    plwidth(1.0);
    if (!texts.empty()) {
      PLFLT lw, lh;
      const PLINT n = static_cast<PLINT>(texts.size());
      std::vector<PLINT> text_colors(n, 1), box_colors(n, 0), box_patterns(n, 0);
      std::vector<PLFLT> box_scales(n, 0.0), box_widths(n, 0.0);
      plschr(0.0, 0.7);
      pllegend(&lw, &lh, PL_LEGEND_BACKGROUND | PL_LEGEND_BOUNDING_BOX,
               PL_POSITION_RIGHT | PL_POSITION_TOP | PL_POSITION_INSIDE, 0.01, 0.02, 0.08, 0, 1, 1,
               0, 0, n, opt.data(), 0.8, 0.7, 1.6, 0.0, text_colors.data(), texts.data(),
               box_colors.data(), box_patterns.data(), box_scales.data(), box_widths.data(),
               colors.data(), styles.data(), widths.data(), symcolors.data(), symscales.data(),
               symnumbers.data(), symbols.data());
    }
  }
  plend();
  return read_whole_png(path);
}

}  // namespace auvdive::report
