#include "src/render/sea_surface.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace auvdive::render {

double elevation_bound(const ocean::WaveField& waves) {
  double sum = 0.0, variance = 0.0;
  for (const ocean::WaveComponent& c : waves.components()) {
    sum += std::abs(c.amplitude);
    variance += 0.5 * c.amplitude * c.amplitude;
  }
  return std::max(0.05, std::min(sum, 4.5 * std::sqrt(variance)));
}

SeaSurface::SeaSurface(std::shared_ptr<const ocean::WaveField> waves, const SeaPatchSpec& patch)
    : waves_(std::move(waves)), patch_(patch) {
  if (!waves_) throw std::invalid_argument("render: the sea surface needs a wave field");
  if (!(patch.max_elevation > 0)) throw std::invalid_argument("render: sea patch without a range");
  grid_.assign(static_cast<size_t>(patch.rows) * patch.columns, 0.0f);
}

double SeaSurface::elevation(double t, double x, double y) const {
  return waves_->elevation(t, x, -y);
}

void SeaSurface::update(double t, double cx, double cy, bool from_below, mjModel* m, int hfield) {
  const int nr = patch_.rows, nc = patch_.columns;
  if (hfield < 0 || hfield >= m->nhfield || m->hfield_nrow[hfield] != nr ||
      m->hfield_ncol[hfield] != nc) {
    throw std::invalid_argument("render: the sea heightfield does not match the patch");
  }
  const double hl = patch_.half_length, hw = patch_.half_width, amp = patch_.max_elevation;

  // elevations on the world grid: row r at world y = cy - hw + r dy, which
  // is wave y = -(cy - hw) - r dy
  const double dx = 2.0 * hl / (nc - 1), dy = 2.0 * hw / (nr - 1);
  if (waves_->is_calm()) {
    std::fill(grid_.begin(), grid_.end(), 0.0f);
  } else {
    waves_->elevation_grid(t, cx - hl, -(cy - hw), dx, -dy, nc, nr, grid_.data());
  }

  // heightfield data in [0, 1] over [-amp, amp]
  float* data = m->hfield_data + m->hfield_adr[hfield];
  const float inv = static_cast<float>(1.0 / (2.0 * amp));
  const float famp = static_cast<float>(amp);
  for (int r = 0; r < nr; ++r) {
    // seen from below: the turned-over field's row r lies at world row nr-1-r
    const float* src = grid_.data() + static_cast<size_t>(from_below ? nr - 1 - r : r) * nc;
    float* dst = data + static_cast<size_t>(r) * nc;
    for (int c = 0; c < nc; ++c) {
      const float h = std::clamp((src[c] + famp) * inv, 0.0f, 1.0f);
      dst[c] = from_below ? 1.0f - h : h;
    }
  }

  // pose: base at -amp facing down (above) or turned over with its base at
  // +amp facing up (below), so the elevation surface is at eta either way
  pos_[0] = static_cast<float>(cx);
  pos_[1] = static_cast<float>(cy);
  pos_[2] = static_cast<float>(from_below ? amp : -amp);
  const float flip = from_below ? -1.0f : 1.0f;
  const float mat[9] = {1, 0, 0, 0, flip, 0, 0, 0, flip};
  std::copy(mat, mat + 9, mat_);
}

}  // namespace auvdive::render
