// PNG files of rendered frames (libpng), written by background threads so
// that compression overlaps the rendering of the next frames.
#pragma once

#include <condition_variable>
#include <deque>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace auvdive::render {

// One frame: RGB, width * height * 3 bytes, rows top-down (or bottom-up,
// OpenGL's order, when bottom_up is set).
struct RgbImage {
  int width = 0;
  int height = 0;
  std::vector<unsigned char> rgb;
  bool bottom_up = false;
};

// Writes an 8-bit RGB PNG (top row first whatever the image's row order)
// with zlib level `compression` (0-9; 1 is fast
// and still about three times smaller than raw). Throws
// std::runtime_error naming the file on failure.
void write_png(const std::string& path, const RgbImage& image, int compression = 1);

// Reads an 8-bit RGB or RGBA PNG into top-down RGB (for tests and checks). Throws
// std::runtime_error naming the file on failure.
RgbImage read_png(const std::string& path);

// A bounded queue of frames written to PNG by `threads` worker threads.
// push() blocks while `capacity` frames are waiting, so memory stays
// bounded when compression is slower than rendering.
class PngWriterPool {
 public:
  PngWriterPool(int threads, int capacity, int compression);
  // Waits for the queued frames (errors are dropped; call finish() to see them).
  ~PngWriterPool();
  PngWriterPool(const PngWriterPool&) = delete;
  PngWriterPool& operator=(const PngWriterPool&) = delete;

  // Queues one frame for `path`; the image is shared, not copied.
  void push(std::string path, std::shared_ptr<const RgbImage> image);
  // Waits until every queued frame is written and the workers stop.
  // Throws std::runtime_error with the first write error, if any.
  void finish();

 private:
  struct Job {
    std::string path;
    std::shared_ptr<const RgbImage> image;
  };
  void work();

  int compression_;
  size_t capacity_;
  std::mutex mutex_;
  std::condition_variable not_empty_, not_full_;
  std::deque<Job> jobs_;
  bool closing_ = false;
  std::string first_error_;
  std::vector<std::thread> workers_;
};

}  // namespace auvdive::render
