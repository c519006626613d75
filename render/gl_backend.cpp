#include "render/gl_backend.h"

#include <mutex>
#include <optional>

#include "render/egl_display.h"
#include "render/gl_process.h"

namespace stride::render {
namespace {

std::mutex& choiceMutex() {
  static std::mutex m;
  return m;
}

std::optional<GlChoice>& processChoice() {
  static std::optional<GlChoice> c;
  return c;
}

egl::Display& processDisplay() {
  static egl::Display d;
  return d;
}

GlChoice useEgl(const egl::Display& d) {
  processDisplay() = d;
  egl::makeGlobal();
  return {GlBackend::Egl, "EGL on " + (d.gpu ? d.device + " (GPU)" : std::string("Mesa's software device"))};
}

GlChoice choose(GlRequest request) {
  if (request == GlRequest::OSMesa) return {GlBackend::OSMesa, "OSMesa (software)"};
  egl::Display d;
  std::string why;
  if (request == GlRequest::Egl) {
    if (!egl::openDisplay(false, d, why)) throw GlUnavailable("--gl egl: EGL is unavailable: " + why);
    return useEgl(d);
  }
  if (egl::openDisplay(true, d, why)) return useEgl(d);
  return {GlBackend::OSMesa, "OSMesa (software; EGL not used: " + why + ")"};
}

}  // namespace

GlRequest glRequestFromString(const std::string& s) {
  if (s == "auto") return GlRequest::Auto;
  if (s == "osmesa") return GlRequest::OSMesa;
  if (s == "egl") return GlRequest::Egl;
  throw std::invalid_argument("unknown OpenGL backend \"" + s + "\" (expected osmesa, egl or auto)");
}

const char* toString(GlBackend backend) { return backend == GlBackend::Egl ? "EGL" : "OSMesa"; }

GlChoice selectGl(GlRequest request) {
  std::lock_guard<std::mutex> lock(choiceMutex());
  std::optional<GlChoice>& chosen = processChoice();
  if (!chosen) {
    chosen = choose(request);
    return *chosen;
  }
  const bool other = (request == GlRequest::Egl && chosen->backend != GlBackend::Egl) ||
                     (request == GlRequest::OSMesa && chosen->backend != GlBackend::OSMesa);
  if (other)
    throw std::runtime_error(std::string("this process renders with ") + toString(chosen->backend) +
                             " already; one OpenGL backend per process");
  return *chosen;
}

std::string eglUnavailableReason() {
  egl::Display d;
  std::string why;
  return egl::openDisplay(false, d, why) ? std::string() : why;
}

GlBackend processGlBackend(const egl::Display** display) {
  std::lock_guard<std::mutex> lock(choiceMutex());
  std::optional<GlChoice>& chosen = processChoice();
  if (!chosen) chosen = choose(GlRequest::OSMesa);
  *display = &processDisplay();
  return chosen->backend;
}

}  // namespace stride::render
