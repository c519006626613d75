#include "render/offscreen_context.h"

#include <GL/osmesa.h>

#include <stdexcept>
#include <vector>

namespace stride::render {

struct OffscreenContext::Impl {
  OSMesaContext ctx = nullptr;
  std::vector<unsigned char> buffer;
};

OffscreenContext::OffscreenContext(int width, int height) : impl_(new Impl), width_(width), height_(height) {
  if (width <= 0 || height <= 0 || width > 8192 || height > 8192)
    throw std::runtime_error("offscreen size must be between 1x1 and 8192x8192");
  impl_->ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
  if (!impl_->ctx) throw std::runtime_error("OSMesa: cannot create a context");
  impl_->buffer.resize(static_cast<size_t>(width) * height * 4);
  if (!OSMesaMakeCurrent(impl_->ctx, impl_->buffer.data(), GL_UNSIGNED_BYTE, width, height)) {
    OSMesaDestroyContext(impl_->ctx);
    throw std::runtime_error("OSMesa: cannot make the context current");
  }
}

OffscreenContext::~OffscreenContext() {
  if (impl_->ctx) OSMesaDestroyContext(impl_->ctx);
}

}  // namespace stride::render
