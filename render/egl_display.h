#pragma once
// EGL through libEGL.so.1 loaded at run time with dlopen (never linked; render/gl_backend.h says why): the devices
// of EGL_EXT_device_enumeration, a display on one of them, and surfaceless contexts (MuJoCo renders into its own
// framebuffer object, so no surface is needed). Internal to render/.
#include <EGL/egl.h>

#include <string>

namespace stride::render::egl {

/// An initialized display on one EGL device, with the RGBA8 / depth 24 / stencil 8 OpenGL config of its contexts.
struct Display {
  EGLDisplay display = EGL_NO_DISPLAY;
  EGLConfig config = nullptr;
  std::string device;  ///< "/dev/dri/renderD128", or "software" for Mesa's software device
  bool gpu = false;    ///< not Mesa's software device (EGL_MESA_device_software)
};

/// Opens the first device (GPU devices first; with `gpu_only`, only those) that initializes and makes a context.
/// Returns false and says why in `why` when none does (libEGL missing, no device, ...).
bool openDisplay(bool gpu_only, Display& out, std::string& why);
/// A compatibility-profile OpenGL context on `d` (MuJoCo 2.2 draws with OpenGL 1.5 + framebuffer objects);
/// EGL_NO_CONTEXT on failure, with `why`.
EGLContext createContext(const Display& d, std::string& why);
/// Makes `ctx` current on this thread without a surface (EGL_NO_CONTEXT: releases the thread's context).
bool makeCurrent(const Display& d, EGLContext ctx);
void destroyContext(const Display& d, EGLContext ctx);
/// Makes libEGL's symbols global, so that MuJoCo's loader finds eglGetProcAddress.
void makeGlobal();

}  // namespace stride::render::egl
