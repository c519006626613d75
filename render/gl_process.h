#pragma once
// The process's OpenGL backend as OffscreenContext needs it (internal to render/; render/gl_backend.h chooses it).
#include "render/egl_display.h"
#include "render/gl_backend.h"

namespace stride::render {

/// The chosen backend (OSMesa when none was chosen yet: choosing it now) and, for EGL, the display to use.
GlBackend processGlBackend(const egl::Display** display);

}  // namespace stride::render
