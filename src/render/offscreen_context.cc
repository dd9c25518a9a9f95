#include "src/render/offscreen_context.h"

#include <GL/osmesa.h>

#include <stdexcept>
#include <string>

namespace auvdive::render {

OffscreenContext::OffscreenContext(int width, int height) : width_(width), height_(height) {
  if (width <= 0 || height <= 0) {
    throw std::invalid_argument("offscreen context: width and height must be positive");
  }
  // RGBA, 24-bit depth, 8-bit stencil, no accumulation buffer
  OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
  if (!ctx) throw std::runtime_error("OSMesa: could not create an offscreen OpenGL context");
  context_ = ctx;
  buffer_.resize(static_cast<size_t>(width) * height * 4);
  make_current();
}

OffscreenContext::~OffscreenContext() {
  if (context_) OSMesaDestroyContext(static_cast<OSMesaContext>(context_));
}

void OffscreenContext::make_current() {
  if (!OSMesaMakeCurrent(static_cast<OSMesaContext>(context_), buffer_.data(), GL_UNSIGNED_BYTE,
                         width_, height_)) {
    throw std::runtime_error("OSMesa: could not make the context current (" +
                             std::to_string(width_) + "x" + std::to_string(height_) + ")");
  }
}

}  // namespace auvdive::render
