#include "render/egl_display.h"

#include <EGL/eglext.h>
#include <dlfcn.h>

#include <cstdio>
#include <cstring>
#include <mutex>
#include <vector>

namespace stride::render::egl {
namespace {

constexpr const char* kLibrary = "libEGL.so.1";

/// The functions of libEGL this file calls, resolved once.
struct Api {
  void* handle = nullptr;
  PFNEGLGETPROCADDRESSPROC getProcAddress = nullptr;
  PFNEGLQUERYSTRINGPROC queryString = nullptr;
  PFNEGLGETERRORPROC getError = nullptr;
  PFNEGLINITIALIZEPROC initialize = nullptr;
  PFNEGLTERMINATEPROC terminate = nullptr;
  PFNEGLCHOOSECONFIGPROC chooseConfig = nullptr;
  PFNEGLBINDAPIPROC bindApi = nullptr;
  PFNEGLCREATECONTEXTPROC createContext = nullptr;
  PFNEGLDESTROYCONTEXTPROC destroyContext = nullptr;
  PFNEGLMAKECURRENTPROC makeCurrent = nullptr;
  PFNEGLQUERYDEVICESEXTPROC queryDevices = nullptr;
  PFNEGLQUERYDEVICESTRINGEXTPROC queryDeviceString = nullptr;
  PFNEGLGETPLATFORMDISPLAYEXTPROC getPlatformDisplay = nullptr;
  std::string error;  ///< why libEGL is unusable (empty: usable)
};

template <typename F>
void resolve(void* handle, const char* name, F& f) {
  f = reinterpret_cast<F>(dlsym(handle, name));
}

const Api& api() {
  static const Api a = [] {
    Api x;
    x.handle = dlopen(kLibrary, RTLD_NOW | RTLD_LOCAL);
    if (!x.handle) {
      const char* e = dlerror();
      x.error = std::string("cannot load ") + kLibrary + (e ? std::string(": ") + e : "");
      return x;
    }
    resolve(x.handle, "eglGetProcAddress", x.getProcAddress);
    resolve(x.handle, "eglQueryString", x.queryString);
    resolve(x.handle, "eglGetError", x.getError);
    resolve(x.handle, "eglInitialize", x.initialize);
    resolve(x.handle, "eglTerminate", x.terminate);
    resolve(x.handle, "eglChooseConfig", x.chooseConfig);
    resolve(x.handle, "eglBindAPI", x.bindApi);
    resolve(x.handle, "eglCreateContext", x.createContext);
    resolve(x.handle, "eglDestroyContext", x.destroyContext);
    resolve(x.handle, "eglMakeCurrent", x.makeCurrent);
    if (!x.getProcAddress || !x.queryString || !x.getError || !x.initialize || !x.terminate || !x.chooseConfig ||
        !x.bindApi || !x.createContext || !x.destroyContext || !x.makeCurrent) {
      x.error = std::string(kLibrary) + " lacks EGL 1.4 functions";
      return x;
    }
    const char* ext = x.queryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
    if (!ext || !std::strstr(ext, "EGL_EXT_device_enumeration") || !std::strstr(ext, "EGL_EXT_platform_device")) {
      x.error = "libEGL has no device platform (EGL_EXT_device_enumeration, EGL_EXT_platform_device)";
      return x;
    }
    x.queryDevices = reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(x.getProcAddress("eglQueryDevicesEXT"));
    x.queryDeviceString =
        reinterpret_cast<PFNEGLQUERYDEVICESTRINGEXTPROC>(x.getProcAddress("eglQueryDeviceStringEXT"));
    x.getPlatformDisplay =
        reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(x.getProcAddress("eglGetPlatformDisplayEXT"));
    if (!x.queryDevices || !x.queryDeviceString || !x.getPlatformDisplay)
      x.error = "libEGL does not resolve its device functions";
    return x;
  }();
  return a;
}

bool hasExtension(const char* list, const char* name) {
  if (!list) return false;
  const size_t n = std::strlen(name);
  for (const char* p = std::strstr(list, name); p; p = std::strstr(p + n, name))
    if ((p == list || p[-1] == ' ') && (p[n] == ' ' || p[n] == '\0')) return true;
  return false;
}

std::string errorText(const char* what) {
  char code[16];
  std::snprintf(code, sizeof code, "0x%04x", static_cast<unsigned>(api().getError()));
  return std::string(what) + " failed (EGL error " + code + ")";
}

/// Initializes a display on `device` and checks that it makes a context; false with `why` otherwise.
bool tryDevice(EGLDeviceEXT device, Display& d, std::string& why) {
  const Api& a = api();
  d.display = a.getPlatformDisplay(EGL_PLATFORM_DEVICE_EXT, device, nullptr);
  EGLint major = 0, minor = 0;
  if (d.display == EGL_NO_DISPLAY || !a.initialize(d.display, &major, &minor)) {
    why = d.device + ": " + errorText("eglInitialize");
    return false;
  }
  if (!hasExtension(a.queryString(d.display, EGL_EXTENSIONS), "EGL_KHR_surfaceless_context")) {
    why = d.device + ": no EGL_KHR_surfaceless_context";
    a.terminate(d.display);
    return false;
  }
  const EGLint attribs[] = {EGL_RED_SIZE, 8, EGL_GREEN_SIZE, 8, EGL_BLUE_SIZE, 8, EGL_ALPHA_SIZE, 8,
                            EGL_DEPTH_SIZE, 24, EGL_STENCIL_SIZE, 8, EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT,
                            EGL_SURFACE_TYPE, 0, EGL_NONE};  // no surface: any surface type
  EGLint n = 0;
  if (!a.chooseConfig(d.display, attribs, &d.config, 1, &n) || n < 1) {
    why = d.device + ": no RGBA8 OpenGL config with depth and stencil";
    a.terminate(d.display);
    return false;
  }
  EGLContext ctx = createContext(d, why);
  if (ctx == EGL_NO_CONTEXT) {
    a.terminate(d.display);
    return false;
  }
  destroyContext(d, ctx);
  return true;
}

}  // namespace

bool openDisplay(bool gpu_only, Display& out, std::string& why) {
  const Api& a = api();
  if (!a.error.empty()) {
    why = a.error;
    return false;
  }
  EGLDeviceEXT devices[16];
  EGLint n = 0;
  if (!a.queryDevices(16, devices, &n) || n == 0) {
    why = "no EGL device";
    return false;
  }
  std::vector<Display> candidates;  // GPU devices first, in EGL's order
  std::vector<EGLDeviceEXT> handles;
  for (int pass = 0; pass < 2; ++pass)
    for (int i = 0; i < n; ++i) {
      const char* ext = a.queryDeviceString(devices[i], EGL_EXTENSIONS);
      const bool gpu = !hasExtension(ext, "EGL_MESA_device_software");
      if (gpu != (pass == 0) || (!gpu && gpu_only)) continue;
      Display d;
      d.gpu = gpu;
      const char* file = hasExtension(ext, "EGL_EXT_device_drm")
                             ? a.queryDeviceString(devices[i], EGL_DRM_DEVICE_FILE_EXT)
                             : nullptr;
      d.device = !gpu ? "software" : file ? file : "device " + std::to_string(i);
      candidates.push_back(d);
      handles.push_back(devices[i]);
    }
  if (candidates.empty()) {
    why = "no GPU EGL device (only Mesa's software device)";
    return false;
  }
  std::string reasons;
  for (size_t i = 0; i < candidates.size(); ++i) {
    std::string r;
    if (tryDevice(handles[i], candidates[i], r)) {
      out = candidates[i];
      return true;
    }
    reasons += (reasons.empty() ? "" : "; ") + r;
  }
  why = reasons;
  return false;
}

EGLContext createContext(const Display& d, std::string& why) {
  const Api& a = api();
  if (!a.bindApi(EGL_OPENGL_API)) {
    why = d.device + ": " + errorText("eglBindAPI(EGL_OPENGL_API)");
    return EGL_NO_CONTEXT;
  }
  EGLContext ctx = a.createContext(d.display, d.config, EGL_NO_CONTEXT, nullptr);
  if (ctx == EGL_NO_CONTEXT) why = d.device + ": " + errorText("eglCreateContext");
  return ctx;
}

bool makeCurrent(const Display& d, EGLContext ctx) {
  api().bindApi(EGL_OPENGL_API);  // the bound API is per thread
  return api().makeCurrent(d.display, EGL_NO_SURFACE, EGL_NO_SURFACE, ctx) == EGL_TRUE;
}

void destroyContext(const Display& d, EGLContext ctx) { api().destroyContext(d.display, ctx); }

void makeGlobal() {
  // Already loaded: RTLD_NOLOAD only changes its scope to global.
  dlopen(kLibrary, RTLD_NOW | RTLD_GLOBAL | RTLD_NOLOAD);
}

}  // namespace stride::render::egl
