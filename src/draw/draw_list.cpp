#include "draw/draw_list.h"

namespace geofig::draw {

Panel full_image_panel(const DrawList& list, const Camera& camera) {
  Panel p;
  p.viewport = Viewport{0, 0, list.width_px, list.height_px};
  p.camera = camera;
  return p;
}

std::vector<Viewport> side_by_side(int width_px, int height_px, int n) {
  std::vector<Viewport> v;
  for (int i = 0; i < n; ++i) {
    const int x0 = width_px * i / n, x1 = width_px * (i + 1) / n;
    v.push_back(Viewport{x0, 0, x1 - x0, height_px});
  }
  return v;
}

}  // namespace geofig::draw
