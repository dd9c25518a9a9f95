// A headless OpenGL context: OSMesa (Mesa's software rasterizer), with no
// X server and no GPU, made current on the calling thread for MuJoCo's
// renderer.
#pragma once

#include <vector>

namespace auvdive::render {

class OffscreenContext {
 public:
  // Creates an RGBA context with a 24-bit depth and 8-bit stencil buffer
  // and makes it current on this thread with a width x height colour
  // buffer of its own. Throws std::runtime_error when OSMesa fails.
  OffscreenContext(int width, int height);
  ~OffscreenContext();
  OffscreenContext(const OffscreenContext&) = delete;
  OffscreenContext& operator=(const OffscreenContext&) = delete;

  // Makes the context current again (after another context was used).
  void make_current();

 private:
  void* context_ = nullptr;  // OSMesaContext
  std::vector<unsigned char> buffer_;
  int width_, height_;
};

}  // namespace auvdive::render
