// contact_sheet.png: frames of a render at evenly spaced times, downscaled
// into a grid (3 x 3 by default: the sheet is the frame's size), each with
// the HUD's values
// of its frame written at its top left, for a look at a run without
// playing its video.
#pragma once

#include <string>
#include <vector>

#include "src/render/frame_renderer.h"
#include "src/render/png_writer.h"

namespace auvdive::render {

// The indices of `count` frames of n evenly spaced from the first to the
// last (rounded; all n when n <= count).
std::vector<int> contact_sheet_frames(int n, int count);

// `image` scaled down to width x height by averaging the source pixels
// each target pixel covers (keeps the row order). Throws
// std::invalid_argument when the target is larger than the source.
RgbImage downscale(const RgbImage& image, int width, int height);

class ContactSheet {
 public:
  // A sheet for a render of `frames` frames of frame_width x frame_height:
  // tiles of 1 / columns of the frame's width and height (rows <= columns,
  // so that the sheet fits in the frame).
  ContactSheet(int frames, int frame_width, int frame_height, int columns = 3, int rows = 3);

  // Whether frame k is one of the sheet's.
  bool wants(int k) const;
  // Puts frame k (full size, either row order) into its tile, with its caption.
  void add(int k, const RgbImage& frame, std::string caption);

  // Writes the sheet to path (PNG), the captions drawn with the renderer's
  // font (the renderer's next frame must be drawn again). Throws
  // std::runtime_error when the file cannot be written.
  void write(FrameRenderer& renderer, const std::string& path) const;

  const std::vector<int>& frames() const { return frames_; }

 private:
  int columns_, rows_, tile_w_, tile_h_;
  std::vector<int> frames_;
  RgbImage sheet_;  // bottom-up, columns * tile_w x rows * tile_h
  std::vector<std::string> captions_;
};

}  // namespace auvdive::render
