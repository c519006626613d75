#include "render/offscreen_context.h"

#include <GL/osmesa.h>

#include <stdexcept>
#include <vector>

#include "render/gl_process.h"

namespace stride::render {

struct OffscreenContext::Impl {
  GlBackend backend = GlBackend::OSMesa;
  OSMesaContext osmesa = nullptr;
  std::vector<unsigned char> buffer;  // OSMesa's colour buffer
  const egl::Display* display = nullptr;
  EGLContext egl_context = EGL_NO_CONTEXT;

  void makeOSMesa(int width, int height);
  void makeEgl();
};

void OffscreenContext::Impl::makeOSMesa(int width, int height) {
  osmesa = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
  if (!osmesa) throw std::runtime_error("OSMesa: cannot create a context");
  buffer.resize(static_cast<size_t>(width) * height * 4);
  if (!OSMesaMakeCurrent(osmesa, buffer.data(), GL_UNSIGNED_BYTE, width, height)) {
    OSMesaDestroyContext(osmesa);
    throw std::runtime_error("OSMesa: cannot make the context current");
  }
}

void OffscreenContext::Impl::makeEgl() {
  std::string why;
  egl_context = egl::createContext(*display, why);
  if (egl_context == EGL_NO_CONTEXT) throw std::runtime_error("EGL: cannot create a context: " + why);
  if (!egl::makeCurrent(*display, egl_context)) {
    egl::destroyContext(*display, egl_context);
    throw std::runtime_error("EGL: cannot make the context current on " + display->device);
  }
}

OffscreenContext::OffscreenContext(int width, int height) : impl_(new Impl), width_(width), height_(height) {
  if (width <= 0 || height <= 0 || width > 8192 || height > 8192)
    throw std::runtime_error("offscreen size must be between 1x1 and 8192x8192");
  impl_->backend = processGlBackend(&impl_->display);
  if (impl_->backend == GlBackend::Egl)
    impl_->makeEgl();
  else
    impl_->makeOSMesa(width, height);
}

OffscreenContext::~OffscreenContext() {
  if (impl_->osmesa) OSMesaDestroyContext(impl_->osmesa);
  if (impl_->egl_context != EGL_NO_CONTEXT) {
    egl::makeCurrent(*impl_->display, EGL_NO_CONTEXT);
    egl::destroyContext(*impl_->display, impl_->egl_context);
  }
}

GlBackend OffscreenContext::backend() const { return impl_->backend; }

}  // namespace stride::render
