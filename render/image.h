#pragma once
// An 8-bit RGB image, rows top to bottom.
#include <cstdint>
#include <string>
#include <vector>

namespace stride::render {

struct Image {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb;  ///< width * height * 3
  std::uint8_t* pixel(int x, int y) { return &rgb[(static_cast<size_t>(y) * width + x) * 3]; }
  const std::uint8_t* pixel(int x, int y) const { return &rgb[(static_cast<size_t>(y) * width + x) * 3]; }
};

/// Writes a PNG atomically; throws std::runtime_error naming the path on failure.
void writePng(const Image& image, const std::string& path);
/// Reads an 8-bit RGB or RGBA PNG (alpha dropped); throws std::runtime_error naming the path on failure.
Image readPng(const std::string& path);

}  // namespace stride::render
