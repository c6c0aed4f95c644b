#include "draw/test_bitmap.h"

#include <algorithm>
#include <cstdlib>

namespace geofig::draw {

LabelBitmap test_label_bitmap(std::string_view text, int height_px) {
  LabelBitmap b;
  b.height = std::max(4, height_px);
  b.width = std::max(4, int(text.size()) * b.height * 6 / 10);
  b.baseline = b.height * 8 / 10;
  b.coverage.assign(size_t(b.width) * size_t(b.height), 0);
  const int t = std::max(1, b.height / 10);
  for (int y = 0; y < b.height; ++y) {
    for (int x = 0; x < b.width; ++x) {
      const bool frame = x < t || y < t || x >= b.width - t || y >= b.height - t;
      const bool diagonal = std::abs(x * b.height - y * b.width) < t * b.width;
      if (frame || diagonal) b.coverage[size_t(y) * size_t(b.width) + size_t(x)] = 255;
    }
  }
  return b;
}

}  // namespace geofig::draw
