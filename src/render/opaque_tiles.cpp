#include "render/opaque_tiles.h"

#include <algorithm>

namespace geofig::render {

OpaqueTiles::OpaqueTiles(const draw::Viewport& viewport)
    : viewport_(viewport),
      columns_(std::max(0, (viewport.width + kTile - 1) / kTile)),
      rows_(std::max(0, (viewport.height + kTile - 1) / kTile)),
      marked_(size_t(columns_) * size_t(rows_), false) {}

void OpaqueTiles::add(const PixelRect& r) {
  const PixelRect c = r.clipped(viewport_);
  if (c.empty()) return;
  const int cx0 = (c.x0 - viewport_.x) / kTile, cx1 = (c.x1 - 1 - viewport_.x) / kTile;
  const int cy0 = (c.y0 - viewport_.y) / kTile, cy1 = (c.y1 - 1 - viewport_.y) / kTile;
  for (int row = cy0; row <= cy1; ++row) {
    for (int col = cx0; col <= cx1; ++col) marked_[size_t(row) * size_t(columns_) + size_t(col)] = true;
  }
}

std::vector<PixelRect> OpaqueTiles::rectangles() const {
  std::vector<PixelRect> done;
  std::vector<PixelRect> open;  // the runs of the row above, still growing downwards
  for (int row = 0; row < rows_; ++row) {
    std::vector<PixelRect> runs;
    for (int col = 0; col < columns_;) {
      if (!marked_[size_t(row) * size_t(columns_) + size_t(col)]) {
        ++col;
        continue;
      }
      const int first = col;
      while (col < columns_ && marked_[size_t(row) * size_t(columns_) + size_t(col)]) ++col;
      runs.push_back(PixelRect{viewport_.x + first * kTile, viewport_.y + row * kTile, viewport_.x + col * kTile,
                               viewport_.y + (row + 1) * kTile}
                         .clipped(viewport_));
    }
    std::vector<PixelRect> still_open;
    for (PixelRect& run : runs) {
      const auto above = std::find_if(open.begin(), open.end(), [&](const PixelRect& o) { return o.x0 == run.x0 && o.x1 == run.x1; });
      if (above != open.end()) {
        run.y0 = above->y0;
        open.erase(above);
      }
      still_open.push_back(run);
    }
    done.insert(done.end(), open.begin(), open.end());
    open = std::move(still_open);
  }
  done.insert(done.end(), open.begin(), open.end());
  return done;
}

}  // namespace geofig::render
