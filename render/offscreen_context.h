#pragma once
// A headless OpenGL context: OSMesa software rendering (no display, no GPU). MuJoCo renders into its own offscreen
// framebuffer inside it; this context only has to be current.
#include <memory>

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

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  int width_, height_;
};

}  // namespace stride::render
