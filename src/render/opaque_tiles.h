// The part of a panel that opaque triangles can touch, as a few rectangles.
//
// The opaque pass is drawn multisampled, and on llvmpipe a multisampled
// target costs for every pixel it clears and resolves, drawn on or not (the
// pass's fixed cost: a figure's few cone arrows spanning it cleared and
// resolved nearly all of its 4x samples). The triangles' own pixel bounds,
// gathered into tiles, keep that work where the triangles are.
#pragma once

#include <vector>

#include "draw/camera.h"
#include "render/pixel_rect.h"

namespace geofig::render {

class OpaqueTiles {
 public:
  static constexpr int kTile = 32;  // pixels of the target, a side

  explicit OpaqueTiles(const draw::Viewport& viewport);
  // Marks every tile that `r` (clipped to the viewport) touches.
  void add(const PixelRect& r);
  // The marked tiles as rectangles: runs along each row of tiles, a run
  // joined with the one below it when they span the same columns. They do
  // not overlap, and every marked pixel of the viewport is in one.
  std::vector<PixelRect> rectangles() const;

 private:
  draw::Viewport viewport_;
  int columns_ = 0, rows_ = 0;
  std::vector<bool> marked_;
};

}  // namespace geofig::render
