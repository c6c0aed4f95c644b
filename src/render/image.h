// An 8-bit RGBA image, rows top to bottom (as in a PNG file).
#pragma once

#include <cstdint>
#include <vector>

namespace geofig::render {

struct Image {
  int width = 0, height = 0;
  std::vector<uint8_t> rgba;  // width * height * 4
  uint8_t* pixel(int x, int y) { return &rgba[(size_t(y) * size_t(width) + size_t(x)) * 4]; }
  const uint8_t* pixel(int x, int y) const { return &rgba[(size_t(y) * size_t(width) + size_t(x)) * 4]; }
};

}  // namespace geofig::render
