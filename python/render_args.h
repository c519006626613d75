#pragma once
// stride.RenderOptions: what the CLI's --size, --fps and --camera set for every render.
#include <stdexcept>
#include <string>

#include "render/view.h"

namespace stride::py {

struct RenderArgs {
  int width = 1280, height = 720;  ///< --size WxH (even, 16..8192)
  int fps = 30;                    ///< --fps (1..120)
  std::string camera = "top";      ///< --camera top | follow

  /// The view, after the checks of the CLI's --size and --fps (InputError naming the field otherwise).
  render::ViewOptions view() const;
};

}  // namespace stride::py
