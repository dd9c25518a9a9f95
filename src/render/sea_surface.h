// The sea surface drawn as a MuJoCo heightfield, refilled every frame from
// the run's wave realization on a patch that follows the vehicle.
//
// A MuJoCo heightfield is a solid: an elevation surface facing up over a
// flat base facing down. Seen from below, the base would hide the waves,
// so for a camera under water the same heightfield is drawn turned over
// (rotated 180 degrees about x) with the elevations mirrored, which puts
// the wavy surface on its downward face.
//
// Frames: MuJoCo's world is z-up with x along the course and y to port;
// the WaveField's y is to starboard, so y_wave = -y_world, and its
// elevation eta (up +) is world z above the mean surface z = 0.
#pragma once

#include <mujoco/mujoco.h>

#include <memory>
#include <vector>

#include "src/ocean/wave_field.h"
#include "src/render/render_model.h"

namespace auvdive::render {

// A bound on |eta| for the heightfield's range: the sum of the amplitudes,
// at most 4.5 standard deviations of the elevation (exceeded by a crest
// about once in e^10 waves), at least 5 cm.
double elevation_bound(const ocean::WaveField& waves);

class SeaSurface {
 public:
  // patch.max_elevation must be set (> 0).
  SeaSurface(std::shared_ptr<const ocean::WaveField> waves, const SeaPatchSpec& patch);

  // Recomputes the elevations at time t on the patch centred on world
  // (cx, cy), writes them into heightfield `hfield` of m for a view from
  // below or above, and remembers the pose the geom must take.
  void update(double t, double cx, double cy, bool from_below, mjModel* m, int hfield);

  // The sea geom's pose for the last update (world position, row-major
  // 3x3 rotation), to put on its mjvGeom in the scene.
  const float* pos() const { return pos_; }
  const float* mat() const { return mat_; }

  // Elevation eta (up +) of the sea at world (x, y) and time t.
  double elevation(double t, double x, double y) const;

  const ocean::WaveField& waves() const { return *waves_; }

 private:
  std::shared_ptr<const ocean::WaveField> waves_;
  SeaPatchSpec patch_;
  std::vector<float> grid_;
  float pos_[3] = {0, 0, 0};
  float mat_[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
};

}  // namespace auvdive::render
