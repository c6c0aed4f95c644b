#include "render/pixel_rect.h"

#include <algorithm>

namespace geofig::render {

void PixelRect::add(const PixelRect& o) {
  if (o.empty()) return;
  if (empty()) {
    *this = o;
    return;
  }
  x0 = std::min(x0, o.x0); y0 = std::min(y0, o.y0); x1 = std::max(x1, o.x1); y1 = std::max(y1, o.y1);
}

PixelRect PixelRect::clipped(const draw::Viewport& v) const {
  return PixelRect{std::max(x0, v.x), std::max(y0, v.y), std::min(x1, v.x + v.width), std::min(y1, v.y + v.height)};
}

}  // namespace geofig::render
