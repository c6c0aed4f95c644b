#include "draw/draw_list.h"

#include <algorithm>
#include <cmath>

namespace geofig::draw {

Panel full_image_panel(const DrawList& list, const Camera& camera) {
  Panel p;
  p.viewport = Viewport{0, 0, list.width_px, list.height_px};
  p.camera = camera;
  return p;
}

std::vector<Viewport> side_by_side(int width_px, int height_px, int n) { return panel_grid(width_px, height_px, n, n); }

std::vector<Viewport> panel_grid(int width_px, int height_px, int n, int columns, const std::vector<double>& weights) {
  std::vector<Viewport> v;
  if (n <= 0) return v;
  columns = std::clamp(columns, 1, n);
  const int rows = (n + columns - 1) / columns;
  const auto weight = [&](int i) { return i < n && size_t(i) < weights.size() ? weights[size_t(i)] : 1.0; };
  for (int i = 0; i < n; ++i) {
    const int c = i % columns, r = i / columns, first = r * columns;
    double before = 0, row = 0;
    for (int k = 0; k < columns; ++k) {
      row += weight(first + k);
      if (k < c) before += weight(first + k);
    }
    // Whole pixels from the row's running sum, so neighbours share their edge.
    const int x0 = int(std::floor(width_px * before / row + 1e-9));
    const int x1 = int(std::floor(width_px * (before + weight(i)) / row + 1e-9));
    const int y0 = height_px * r / rows, y1 = height_px * (r + 1) / rows;
    v.push_back(Viewport{x0, y0, x1 - x0, y1 - y0});
  }
  return v;
}

}  // namespace geofig::draw
