#pragma once
// Parsing of "WxH" size options.
#include <cstdio>
#include <string>
#include <utility>

#include "planner/core/input_error.h"

namespace stride::app {

/// "1280x720" -> (1280, 720); sizes must be in 16..8192 and even (H.264 with yuv420p needs even sizes).
inline std::pair<int, int> parseSize(const std::string& s) {
  int w = 0, h = 0;
  char tail = 0;
  if (std::sscanf(s.c_str(), "%dx%d%c", &w, &h, &tail) != 2 || w < 16 || h < 16 || w > 8192 || h > 8192 || w % 2 ||
      h % 2)
    throw InputError("", "--size", "expected WxH with even W, H in 16..8192, got \"" + s + "\"");
  return {w, h};
}

}  // namespace stride::app
