// A rectangle of target pixels, top-down, half-open.
#pragma once

#include "draw/camera.h"

namespace geofig::render {

// Empty when x1 <= x0 or y1 <= y0.
struct PixelRect {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  bool empty() const { return x1 <= x0 || y1 <= y0; }
  void add(const PixelRect& o);
  bool overlaps(const PixelRect& o) const {
    return !empty() && !o.empty() && x0 < o.x1 && o.x0 < x1 && y0 < o.y1 && o.y0 < y1;
  }
  PixelRect clipped(const draw::Viewport& v) const;
  PixelRect clipped(const PixelRect& r) const { return clipped(draw::Viewport{r.x0, r.y0, r.x1 - r.x0, r.y1 - r.y0}); }
};

}  // namespace geofig::render
