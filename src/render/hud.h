// The head-up display drawn over each frame: time, depth, pitch, elevator
// angles, the controller, observer and sea state, and two live panels of
// depth and pitch against their references (MuJoCo's mjvFigure); with a
// roll series (a 6-DOF run) also the roll, in the text and a third panel
// above the other two. Without one the HUD is drawn as before.
#pragma once

#include <mujoco/mujoco.h>

#include <memory>
#include <string>
#include <vector>

namespace auvdive::render {

// What the HUD shows besides the numbers: fixed for a run.
struct HudLabels {
  std::string controller;  // e.g. "pc-nmol"
  std::string observer;    // e.g. "roso"
  std::string sea;         // e.g. "pierson-moskowitz Hs 0.88 m T0 7.5 s"
  std::string note;        // a further line under the sea ("" none), e.g. a load scale
};

// The series of a rendered run, one entry per frame (SNAME, radians);
// wave: the drawn sea's elevation above the hull's centre [m, up +]
// (empty: not shown); roll: SNAME, starboard down + [rad] (empty: not
// shown).
struct HudSeries {
  std::vector<double> t, depth, pitch, bow, stern, depth_ref, pitch_ref, wave;
  std::vector<double> roll;
  int frames() const { return static_cast<int>(t.size()); }
};

class Hud {
 public:
  // Throws std::invalid_argument when the series' vectors differ in length
  // (wave and roll may also be empty).
  Hud(HudLabels labels, HudSeries series);
  ~Hud();

  // Draws the HUD of frame k (its text, and the panels from frame 0 to k)
  // into viewport with the renderer's context.
  void draw(int k, mjrRect viewport, const mjrContext* con);

  const HudSeries& series() const { return series_; }
  const HudLabels& labels() const { return labels_; }

  // The HUD's values of frame k in two short lines (contact sheets).
  std::string caption(int k) const;

 private:
  // Fills one panel with series a (solid) and its reference b (dashed
  // colour; none when b is null) up to frame k, at most mjMAXLINEPNT
  // points each.
  void fill_panel(mjvFigure* fig, const std::vector<double>& a, const std::vector<double>* b,
                  double scale, int k);

  HudLabels labels_;
  HudSeries series_;
  std::unique_ptr<mjvFigure> depth_fig_, pitch_fig_;
  std::unique_ptr<mjvFigure> roll_fig_;  // null without a roll series
};

}  // namespace auvdive::render
