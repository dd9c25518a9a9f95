#include "src/render/png_writer.h"

#include <png.h>

#include <algorithm>
#include <cstdio>
#include <stdexcept>

namespace auvdive::render {
namespace {

// A FILE* that closes itself.
struct File {
  std::FILE* f;
  explicit File(std::FILE* file) : f(file) {}
  ~File() {
    if (f) std::fclose(f);
  }
};

}  // namespace

void write_png(const std::string& path, const RgbImage& image, int compression) {
  if (image.width <= 0 || image.height <= 0 ||
      image.rgb.size() != static_cast<size_t>(image.width) * image.height * 3) {
    throw std::runtime_error(path + ": image size does not match its pixels");
  }
  File file(std::fopen(path.c_str(), "wb"));
  if (!file.f) throw std::runtime_error(path + ": cannot open for writing");

  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!png || !info) {
    png_destroy_write_struct(&png, &info);
    throw std::runtime_error(path + ": libpng could not start");
  }
  // libpng reports errors by longjmp; nothing here owns resources that a
  // jump would skip except the structs and the file, handled below
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    throw std::runtime_error(path + ": libpng write error");
  }
  png_init_io(png, file.f);
  png_set_IHDR(png, info, image.width, image.height, 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_set_compression_level(png, compression);
  // the Sub filter only: nearly as small as adaptive filtering at level 1, faster
  png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_SUB);
  png_write_info(png, info);
  const size_t row = static_cast<size_t>(image.width) * 3;
  for (int r = 0; r < image.height; ++r) {
    const int src = image.bottom_up ? image.height - 1 - r : r;
    png_write_row(png, const_cast<png_bytep>(image.rgb.data() + src * row));
  }
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  if (std::fflush(file.f) != 0) throw std::runtime_error(path + ": write error");
}

RgbImage read_png(const std::string& path) {
  File file(std::fopen(path.c_str(), "rb"));
  if (!file.f) throw std::runtime_error(path + ": cannot open");
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!png || !info) {
    png_destroy_read_struct(&png, &info, nullptr);
    throw std::runtime_error(path + ": libpng could not start");
  }
  RgbImage image;
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_read_struct(&png, &info, nullptr);
    throw std::runtime_error(path + ": not a readable PNG");
  }
  png_init_io(png, file.f);
  png_read_info(png, info);
  const int color = png_get_color_type(png, info);
  if (png_get_bit_depth(png, info) != 8 ||
      (color != PNG_COLOR_TYPE_RGB && color != PNG_COLOR_TYPE_RGB_ALPHA)) {
    png_destroy_read_struct(&png, &info, nullptr);
    throw std::runtime_error(path + ": expected an 8-bit RGB or RGBA PNG");
  }
  if (color == PNG_COLOR_TYPE_RGB_ALPHA) png_set_strip_alpha(png);
  png_read_update_info(png, info);
  image.width = static_cast<int>(png_get_image_width(png, info));
  image.height = static_cast<int>(png_get_image_height(png, info));
  image.rgb.resize(static_cast<size_t>(image.width) * image.height * 3);
  const size_t row = static_cast<size_t>(image.width) * 3;
  for (int r = 0; r < image.height; ++r) png_read_row(png, image.rgb.data() + r * row, nullptr);
  png_read_end(png, nullptr);
  png_destroy_read_struct(&png, &info, nullptr);
  return image;
}

PngWriterPool::PngWriterPool(int threads, int capacity, int compression)
    : compression_(compression), capacity_(static_cast<size_t>(std::max(1, capacity))) {
  for (int i = 0; i < std::max(1, threads); ++i) workers_.emplace_back([this] { work(); });
}

PngWriterPool::~PngWriterPool() {
  try {
    finish();
  } catch (...) {
  }
}

void PngWriterPool::push(std::string path, std::shared_ptr<const RgbImage> image) {
  std::unique_lock<std::mutex> lock(mutex_);
  not_full_.wait(lock, [this] { return jobs_.size() < capacity_ || closing_; });
  if (closing_) throw std::logic_error("PngWriterPool: push after finish");
  jobs_.push_back({std::move(path), std::move(image)});
  not_empty_.notify_one();
}

void PngWriterPool::finish() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    closing_ = true;
  }
  not_empty_.notify_all();
  not_full_.notify_all();
  for (std::thread& w : workers_) {
    if (w.joinable()) w.join();
  }
  workers_.clear();
  if (!first_error_.empty()) {
    const std::string e = first_error_;
    first_error_.clear();
    throw std::runtime_error(e);
  }
}

void PngWriterPool::work() {
  while (true) {
    Job job;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      not_empty_.wait(lock, [this] { return !jobs_.empty() || closing_; });
      if (jobs_.empty()) return;  // closing and drained
      job = std::move(jobs_.front());
      jobs_.pop_front();
      not_full_.notify_one();
    }
    try {
      write_png(job.path, *job.image, compression_);
    } catch (const std::exception& e) {
      std::lock_guard<std::mutex> lock(mutex_);
      if (first_error_.empty()) first_error_ = e.what();
    }
  }
}

}  // namespace auvdive::render
