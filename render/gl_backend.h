#pragma once
// The OpenGL backend of the headless contexts (OffscreenContext): OSMesa (Mesa's software rasterizer, linked) or
// EGL (libEGL.so.1, loaded at run time: a GPU's driver where the machine has one, else Mesa's software device).
//
// One backend per process. MuJoCo resolves the OpenGL functions once, at its first mjr_makeContext, through the
// first of eglGetProcAddress, OSMesaGetProcAddress that the process's global symbols hold. OSMesa is linked, so
// its symbol is always there; libEGL is loaded privately (RTLD_LOCAL) to probe it and made global only when EGL is
// chosen, so that MuJoCo then takes eglGetProcAddress. Mixing the backends in one process would hand MuJoCo
// functions of the other library, so the first choice is final.
#include <stdexcept>
#include <string>

namespace stride::render {

enum class GlBackend { OSMesa, Egl };
/// What `--gl` asks for.
enum class GlRequest { Auto, OSMesa, Egl };

/// "osmesa" | "egl" | "auto"; throws std::invalid_argument otherwise.
GlRequest glRequestFromString(const std::string& s);
const char* toString(GlBackend backend);  ///< "OSMesa" | "EGL"

struct GlChoice {
  GlBackend backend = GlBackend::OSMesa;
  /// What was chosen and why, for the user: e.g. "EGL on /dev/dri/renderD128 (GPU)", "OSMesa (no GPU EGL device)"
  /// or "OSMesa (EGL on the GPU failed: ...)".
  std::string description;
};

/// EGL was asked for and cannot be used (no libEGL, no device, no context); the message says which.
struct GlUnavailable : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// Chooses the process's backend. `Egl`: EGL on the first GPU device that makes a context, else on Mesa's software
/// device; throws GlUnavailable when none does. `Auto`: EGL on a GPU device when one exists and makes a context,
/// else OSMesa. `OSMesa`: OSMesa. The first call decides; a later call returns the same choice, and throws
/// std::runtime_error when it asks for the other backend. OffscreenContext chooses OSMesa when nothing was chosen.
GlChoice selectGl(GlRequest request);

/// Why EGL cannot make a context here (empty: it can), probed without choosing it: the process's backend stays
/// unchosen (or as it was). For tests that need EGL.
std::string eglUnavailableReason();

}  // namespace stride::render
