#include "src/render/contact_sheet.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace auvdive::render {

std::vector<int> contact_sheet_frames(int n, int count) {
  std::vector<int> out;
  if (n <= 0 || count <= 0) return out;
  if (n <= count) {
    for (int k = 0; k < n; ++k) out.push_back(k);
    return out;
  }
  for (int i = 0; i < count; ++i) {
    out.push_back(static_cast<int>(std::lround(static_cast<double>(i) * (n - 1) / (count - 1))));
  }
  return out;
}

RgbImage downscale(const RgbImage& image, int width, int height) {
  if (width <= 0 || height <= 0 || width > image.width || height > image.height) {
    throw std::invalid_argument("downscale: the target must be within the source's size");
  }
  RgbImage out;
  out.width = width;
  out.height = height;
  out.bottom_up = image.bottom_up;
  out.rgb.resize(static_cast<size_t>(width) * height * 3);
  for (int y = 0; y < height; ++y) {
    const int y0 = y * image.height / height,
              y1 = std::max(y0 + 1, (y + 1) * image.height / height);
    for (int x = 0; x < width; ++x) {
      const int x0 = x * image.width / width, x1 = std::max(x0 + 1, (x + 1) * image.width / width);
      unsigned sum[3] = {0, 0, 0};
      for (int sy = y0; sy < y1; ++sy) {
        const unsigned char* p =
            image.rgb.data() + (static_cast<size_t>(sy) * image.width + x0) * 3;
        for (int sx = x0; sx < x1; ++sx, p += 3) {
          sum[0] += p[0];
          sum[1] += p[1];
          sum[2] += p[2];
        }
      }
      const unsigned n = static_cast<unsigned>((y1 - y0) * (x1 - x0));
      unsigned char* q = out.rgb.data() + (static_cast<size_t>(y) * width + x) * 3;
      for (int c = 0; c < 3; ++c) q[c] = static_cast<unsigned char>((sum[c] + n / 2) / n);
    }
  }
  return out;
}

ContactSheet::ContactSheet(int frames, int frame_width, int frame_height, int columns, int rows)
    : columns_(columns),
      rows_(rows),
      tile_w_(std::max(1, frame_width / std::max(1, columns))),
      tile_h_(std::max(1, frame_height / std::max(1, columns))),
      frames_(contact_sheet_frames(frames, columns * rows)) {
  if (columns < 1 || rows < 1 || columns > 4 || rows > columns) {
    throw std::invalid_argument("contact sheet: 1 to 4 columns and no more rows than columns");
  }
  sheet_.width = columns_ * tile_w_;
  sheet_.height = rows_ * tile_h_;
  sheet_.bottom_up = true;
  sheet_.rgb.assign(static_cast<size_t>(sheet_.width) * sheet_.height * 3, 0);
  captions_.resize(frames_.size());
}

bool ContactSheet::wants(int k) const {
  return std::binary_search(frames_.begin(), frames_.end(), k);
}

void ContactSheet::add(int k, const RgbImage& frame, std::string caption) {
  const auto it = std::lower_bound(frames_.begin(), frames_.end(), k);
  if (it == frames_.end() || *it != k) return;
  const int i = static_cast<int>(it - frames_.begin());
  const RgbImage tile = downscale(frame, tile_w_, tile_h_);
  // tile i at column i % columns, row i / columns from the top
  const int col = i % columns_, row = i / columns_;
  const int bottom = (rows_ - 1 - row) * tile_h_;
  for (int y = 0; y < tile_h_; ++y) {
    // the sheet is bottom-up; a top-down tile's row y is the sheet's row from the top
    const int src = tile.bottom_up ? y : tile_h_ - 1 - y;
    const unsigned char* p = tile.rgb.data() + static_cast<size_t>(src) * tile_w_ * 3;
    unsigned char* q =
        sheet_.rgb.data() + (static_cast<size_t>(bottom + y) * sheet_.width + col * tile_w_) * 3;
    std::copy(p, p + static_cast<size_t>(tile_w_) * 3, q);
  }
  captions_[i] = std::move(caption);
}

void ContactSheet::write(FrameRenderer& renderer, const std::string& path) const {
  std::vector<std::pair<mjrRect, std::string>> texts;
  for (size_t i = 0; i < frames_.size(); ++i) {
    const int col = static_cast<int>(i) % columns_, row = static_cast<int>(i) / columns_;
    const mjrRect rect{col * tile_w_, (rows_ - 1 - row) * tile_h_, tile_w_, tile_h_};
    texts.emplace_back(rect, captions_[i]);
  }
  const RgbImage out = renderer.overlay_text(sheet_, texts);
  write_png(path, out, 6);
}

}  // namespace auvdive::render
