#include "src/render/hud.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <stdexcept>

#include "controllers/dive_model/units.h"

namespace auvdive::render {
namespace {

// Axis range of a series and its reference over the whole run, padded, so
// the panel does not rescale while the run plays.
void fixed_range(const std::vector<double>& a, const std::vector<double>& b, double scale,
                 double min_span, float* lo, float* hi) {
  double mn = 1e300, mx = -1e300;
  for (const auto* v : {&a, &b}) {
    for (double x : *v) {
      mn = std::min(mn, x * scale);
      mx = std::max(mx, x * scale);
    }
  }
  if (mn > mx) mn = mx = 0.0;
  const double mid = 0.5 * (mn + mx);
  const double half = 0.5 * std::max(mx - mn, min_span) * 1.1;
  *lo = static_cast<float>(mid - half);
  *hi = static_cast<float>(mid + half);
}

void style_panel(mjvFigure* fig, const char* title, const char* a, const char* b) {
  mjv_defaultFigure(fig);
  std::snprintf(fig->title, sizeof(fig->title), "%s", title);
  std::snprintf(fig->linename[0], sizeof(fig->linename[0]), "%s", a);
  std::snprintf(fig->linename[1], sizeof(fig->linename[1]), "%s", b);
  std::snprintf(fig->xformat, sizeof(fig->xformat), "%%.0f");
  std::snprintf(fig->yformat, sizeof(fig->yformat), "%%.2f");
  std::snprintf(fig->minwidth, sizeof(fig->minwidth), "-00.0");
  fig->flg_legend = 1;
  fig->flg_extend = 0;
  fig->flg_ticklabel[0] = 1;
  fig->flg_ticklabel[1] = 1;
  fig->gridsize[0] = 5;
  fig->gridsize[1] = 3;
  fig->linewidth = 2.0f;
  const float figure_rgba[4] = {0.0f, 0.05f, 0.1f, 0.55f};
  const float pane_rgba[4] = {0.0f, 0.0f, 0.0f, 0.35f};
  std::memcpy(fig->figurergba, figure_rgba, sizeof(figure_rgba));
  std::memcpy(fig->panergba, pane_rgba, sizeof(pane_rgba));
  const float line_a[3] = {1.0f, 0.85f, 0.2f};  // the measured value: the hull's yellow
  const float line_b[3] = {1.0f, 0.4f, 0.1f};   // its reference: the marker's orange
  std::memcpy(fig->linergb[0], line_a, sizeof(line_a));
  std::memcpy(fig->linergb[1], line_b, sizeof(line_b));
}

}  // namespace

Hud::Hud(HudLabels labels, HudSeries series)
    : labels_(std::move(labels)),
      series_(std::move(series)),
      depth_fig_(new mjvFigure),
      pitch_fig_(new mjvFigure) {
  const size_t n = series_.t.size();
  for (const auto* v : {&series_.depth, &series_.pitch, &series_.bow, &series_.stern,
                        &series_.depth_ref, &series_.pitch_ref}) {
    if (v->size() != n) throw std::invalid_argument("HUD: the series differ in length");
  }
  if (!series_.wave.empty() && series_.wave.size() != n) {
    throw std::invalid_argument("HUD: the wave series differs in length");
  }
  if (!series_.roll.empty() && series_.roll.size() != n) {
    throw std::invalid_argument("HUD: the roll series differs in length");
  }

  // two panels with axes fixed over the run
  style_panel(depth_fig_.get(), "depth [m] against t [s]", "depth", "reference");
  style_panel(pitch_fig_.get(), "pitch [deg] against t [s]", "pitch", "reference");
  const float t0 = n ? static_cast<float>(series_.t.front()) : 0.0f;
  const float t1 = n ? static_cast<float>(std::max(series_.t.back(), series_.t.front() + 1.0)) : 1;
  for (mjvFigure* f : {depth_fig_.get(), pitch_fig_.get()}) {
    f->range[0][0] = t0;
    f->range[0][1] = t1;
  }
  fixed_range(series_.depth, series_.depth_ref, 1.0, 0.5, &depth_fig_->range[1][0],
              &depth_fig_->range[1][1]);
  fixed_range(series_.pitch, series_.pitch_ref, kRadToDeg, 2.0, &pitch_fig_->range[1][0],
              &pitch_fig_->range[1][1]);
  if (!series_.roll.empty()) {
    // roll has no reference: zero (upright) is drawn dashed instead
    roll_fig_ = std::make_unique<mjvFigure>();
    style_panel(roll_fig_.get(), "roll [deg] against t [s]", "roll", "upright");
    roll_fig_->range[0][0] = t0;
    roll_fig_->range[0][1] = t1;
    fixed_range(series_.roll, std::vector<double>(n, 0.0), kRadToDeg, 2.0, &roll_fig_->range[1][0],
                &roll_fig_->range[1][1]);
  }
}

Hud::~Hud() = default;

void Hud::fill_panel(mjvFigure* fig, const std::vector<double>& a, const std::vector<double>* b,
                     double scale, int k) {
  // frames 0..k, decimated to at most mjMAXLINEPNT points
  const int n = std::min(k + 1, series_.frames());
  const int stride = std::max(1, (n + mjMAXLINEPNT - 1) / mjMAXLINEPNT);
  int p = 0;
  for (int i = 0; i < n && p < mjMAXLINEPNT; i += stride, ++p) {
    const int j = (i + stride >= n) ? n - 1 : i;  // always end on frame k
    fig->linedata[0][2 * p] = static_cast<float>(series_.t[j]);
    fig->linedata[0][2 * p + 1] = static_cast<float>(a[j] * scale);
    fig->linedata[1][2 * p] = static_cast<float>(series_.t[j]);
    fig->linedata[1][2 * p + 1] = static_cast<float>(b ? (*b)[j] * scale : 0.0);
  }
  fig->linepnt[0] = p;
  fig->linepnt[1] = p;
}

void Hud::draw(int k, mjrRect viewport, const mjrContext* con) {
  if (series_.frames() == 0) return;
  k = std::clamp(k, 0, series_.frames() - 1);
  const HudSeries& s = series_;

  // top left: the state
  char names[256], values[512];
  const bool wave = !s.wave.empty(), roll = !s.roll.empty();
  std::snprintf(names, sizeof(names), "time\ndepth\npitch%s\nbow\nstern%s", roll ? "\nroll" : "",
                wave ? "\nwave" : "");
  char wave_text[64] = "", roll_text[48] = "";
  if (wave) std::snprintf(wave_text, sizeof(wave_text), "\n%+.2f m above the hull", s.wave[k]);
  if (roll) std::snprintf(roll_text, sizeof(roll_text), "\n%+.1f deg", s.roll[k] * kRadToDeg);
  std::snprintf(values, sizeof(values),
                "%.2f s\n%.2f m  (ref %.2f)\n%+.1f deg  (ref %+.1f)%s\n%+.1f deg\n%+.1f deg%s",
                s.t[k], s.depth[k], s.depth_ref[k], s.pitch[k] * kRadToDeg,
                s.pitch_ref[k] * kRadToDeg, roll_text, s.bow[k] * kRadToDeg, s.stern[k] * kRadToDeg,
                wave_text);
  mjr_overlay(mjFONT_NORMAL, mjGRID_TOPLEFT, viewport, names, values, con);

  // top right: who controls, in what sea
  char run_names[64], run_values[768];
  const bool note = !labels_.note.empty();
  std::snprintf(run_names, sizeof(run_names), "controller\nobserver\nsea%s", note ? "\n " : "");
  std::snprintf(run_values, sizeof(run_values), "%s\n%s\n%s%s%s", labels_.controller.c_str(),
                labels_.observer.c_str(), labels_.sea.c_str(), note ? "\n" : "",
                labels_.note.c_str());
  mjr_overlay(mjFONT_NORMAL, mjGRID_TOPRIGHT, viewport, run_names, run_values, con);

  // bottom right: the panels, stacked
  fill_panel(depth_fig_.get(), s.depth, &s.depth_ref, 1.0, k);
  fill_panel(pitch_fig_.get(), s.pitch, &s.pitch_ref, kRadToDeg, k);
  const int w = std::max(120, viewport.width * 28 / 100);
  const int h = std::max(60, viewport.height * 21 / 100);
  const mjrRect pitch_rect{viewport.left + viewport.width - w, viewport.bottom, w, h};
  const mjrRect depth_rect{pitch_rect.left, pitch_rect.bottom + h, w, h};
  mjr_figure(depth_rect, depth_fig_.get(), con);
  mjr_figure(pitch_rect, pitch_fig_.get(), con);
  if (roll_fig_) {
    fill_panel(roll_fig_.get(), s.roll, nullptr, kRadToDeg, k);
    mjr_figure(mjrRect{depth_rect.left, depth_rect.bottom + h, w, h}, roll_fig_.get(), con);
  }
}

std::string Hud::caption(int k) const {
  if (series_.frames() == 0) return "";
  k = std::clamp(k, 0, series_.frames() - 1);
  const HudSeries& s = series_;
  char wave[48] = "", roll[48] = "";
  if (!s.wave.empty()) std::snprintf(wave, sizeof(wave), "wave %+.2f m  ", s.wave[k]);
  if (!s.roll.empty()) std::snprintf(roll, sizeof(roll), "  roll %+.1f deg", s.roll[k] * kRadToDeg);
  char buf[256];
  std::snprintf(buf, sizeof(buf),
                "t %.1f s  depth %.2f m  pitch %+.1f deg%s\n%sbow %+.1f  stern %+.1f deg", s.t[k],
                s.depth[k], s.pitch[k] * kRadToDeg, roll, wave, s.bow[k] * kRadToDeg,
                s.stern[k] * kRadToDeg);
  return buf;
}

}  // namespace auvdive::render
