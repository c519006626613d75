#pragma once
// The OpenGL backend of a test process's offscreen goldens: OSMesa, or EGL when STRIDE_TEST_GL=egl
// (RenderGoldenEgl.TheGoldensPassOnEglToo runs the goldens again so; one backend per process: render/gl_backend.h).
#include <cstdio>
#include <cstdlib>
#include <string>

#include "render/gl_backend.h"

namespace stride::test {

/// Chooses the backend on the first call (before any context is made) and prints it as "[ gl ] ...".
inline render::GlBackend testGlBackend() {
  static const render::GlBackend backend = [] {
    const char* env = std::getenv("STRIDE_TEST_GL");
    const bool egl = env && std::string(env) == "egl";
    const render::GlChoice c = render::selectGl(egl ? render::GlRequest::Egl : render::GlRequest::OSMesa);
    std::printf("[ gl ] %s\n", c.description.c_str());
    return c.backend;
  }();
  return backend;
}

}  // namespace stride::test
