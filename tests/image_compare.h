#pragma once
// Screenshot comparison for golden-image tests: a pixel differs when any channel differs by more than
// `channel_tolerance`; the images match when at most `max_fraction` of the pixels differ.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "render/image.h"

namespace stride::test {

struct ImageDiff {
  bool same_size = false;
  double fraction = 1.0;  ///< of pixels beyond the tolerance
  int max_channel_diff = 255;
  Image diff;             ///< differing pixels red on a dimmed copy of the golden
};

inline ImageDiff compareImages(const Image& got, const Image& golden, int channel_tolerance) {
  ImageDiff d;
  if (got.width != golden.width || got.height != golden.height) return d;
  d.same_size = true;
  d.diff = golden;
  long bad = 0;
  d.max_channel_diff = 0;
  for (int y = 0; y < got.height; ++y)
    for (int x = 0; x < got.width; ++x) {
      const auto* a = got.pixel(x, y);
      const auto* b = golden.pixel(x, y);
      int m = 0;
      for (int c = 0; c < 3; ++c) m = std::max(m, std::abs(int(a[c]) - int(b[c])));
      d.max_channel_diff = std::max(d.max_channel_diff, m);
      auto* o = d.diff.pixel(x, y);
      if (m > channel_tolerance) {
        ++bad;
        o[0] = 255, o[1] = 0, o[2] = 0;
      } else {
        for (int c = 0; c < 3; ++c) o[c] = static_cast<std::uint8_t>(o[c] / 3);
      }
    }
  d.fraction = static_cast<double>(bad) / (static_cast<double>(got.width) * got.height);
  return d;
}

/// Compares `img` with tests/golden/NAME.png (or rewrites the golden when STRIDE_UPDATE_GOLDENS is set). A channel
/// may differ by 24/255 (antialiasing, rasterizer rounding); at most 0.5 % of the pixels may exceed that. On failure
/// writes NAME.actual.png and NAME.diff.png into the working folder and reports the measured numbers.
inline void expectMatchesGolden(const Image& img, const std::string& name) {
  const std::string golden = std::string(STRIDE_SOURCE_DIR) + "/tests/golden/" + name + ".png";
  if (std::getenv("STRIDE_UPDATE_GOLDENS")) {
    writePng(img, golden);
    GTEST_SKIP() << "golden rewritten: " << golden;
  }
  ASSERT_TRUE(std::filesystem::exists(golden)) << "missing golden " << golden;
  const Image ref = readPng(golden);
  auto d = compareImages(img, ref, 24);
  if (!d.same_size || d.fraction > 0.005) {
    const std::string out = std::filesystem::current_path().string() + "/" + name;
    writePng(img, out + ".actual.png");
    if (d.same_size) writePng(d.diff, out + ".diff.png");
    ADD_FAILURE() << name << ": " << (d.same_size ? "" : "size differs; ") << 100 * d.fraction
                  << " % of pixels differ by more than 24 (limit 0.5 %), max channel difference " << d.max_channel_diff
                  << "; wrote " << out << ".actual.png and .diff.png";
  }
}

}  // namespace stride::test
