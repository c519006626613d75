#pragma once
// Screenshot comparison for golden-image tests: a pixel differs when any channel differs by more than
// `channel_tolerance`; the images match when at most `max_fraction` of the pixels differ.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "render/image.h"

namespace stride::test {

/// The tolerance of every golden comparison, offscreen and GUI: a pixel differs when a channel differs by more than
/// 24/255 (antialiasing, rasterizer rounding); a frame matches when at most 1e-4 of its pixels differ (13 of
/// 480 x 270, 40 of 800 x 500). Tight enough that one obstacle moved by 0.1 m or one polytope face by 0.05 m fails
/// (tests/test_render.cpp, tests/test_gui.cpp show both).
constexpr int kGoldenChannel = 24;
constexpr double kGoldenFraction = 1e-4;

struct ImageDiff {
  bool same_size = false;
  double fraction = 1.0;  ///< of pixels beyond the tolerance
  int max_channel_diff = 255;
  render::Image diff;             ///< differing pixels red on a dimmed copy of the golden
};

inline ImageDiff compareImages(const render::Image& got, const render::Image& golden, int channel_tolerance) {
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

/// Compares `img` with tests/golden/NAME.png (or rewrites the golden when STRIDE_UPDATE_GOLDENS is set) under
/// kGoldenChannel / kGoldenFraction. On failure writes NAME.actual.png and NAME.diff.png into the working folder and
/// reports the measured numbers. Returns the golden (empty when it was rewritten or is missing).
inline render::Image expectMatchesGolden(const render::Image& img, const std::string& name) {
  const std::string golden = std::string(STRIDE_SOURCE_DIR) + "/tests/golden/" + name + ".png";
  if (std::getenv("STRIDE_UPDATE_GOLDENS")) {
    render::writePng(img, golden);
    std::printf("[ golden ] rewritten: %s\n", golden.c_str());
    return render::Image{};
  }
  EXPECT_TRUE(std::filesystem::exists(golden)) << "missing golden " << golden;
  if (!std::filesystem::exists(golden)) return render::Image{};
  const render::Image ref = render::readPng(golden);
  auto d = compareImages(img, ref, kGoldenChannel);
  std::printf("[ golden ] %s: %ld pixels differ by more than %d (limit %ld)\n", name.c_str(),
              std::lround(d.fraction * img.width * img.height), kGoldenChannel,
              std::lround(kGoldenFraction * img.width * img.height));
  if (!d.same_size || d.fraction > kGoldenFraction) {
    const std::string out = std::filesystem::current_path().string() + "/" + name;
    render::writePng(img, out + ".actual.png");
    if (d.same_size) render::writePng(d.diff, out + ".diff.png");
    ADD_FAILURE() << name << ": " << (d.same_size ? "" : "size differs; ") << 100 * d.fraction
                  << " % of pixels differ by more than " << kGoldenChannel << " (limit " << 100 * kGoldenFraction
                  << " %), max channel difference " << d.max_channel_diff << "; wrote " << out
                  << ".actual.png and .diff.png";
  }
  return ref;
}

}  // namespace stride::test
