#pragma once
// A headless OpenGL context, current on the thread that made it: OSMesa (software, no display, no GPU) or EGL
// without a surface (a GPU's driver, or Mesa's software device), whichever the process chose (render/gl_backend.h;
// OSMesa when nothing was chosen). MuJoCo renders into its own offscreen framebuffer inside it; this context only
// has to be current. Each render thread makes its own.
#include <memory>

#include "render/gl_backend.h"

namespace stride::render {

class OffscreenContext {
 public:
  /// Creates and makes current an RGBA context of at least width x height; throws std::runtime_error on failure.
  OffscreenContext(int width, int height);
  ~OffscreenContext();
  OffscreenContext(const OffscreenContext&) = delete;
  OffscreenContext& operator=(const OffscreenContext&) = delete;
  int width() const { return width_; }
  int height() const { return height_; }
  GlBackend backend() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  int width_, height_;
};

}  // namespace stride::render
