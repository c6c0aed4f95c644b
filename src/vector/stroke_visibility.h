// Which parts of a stroke the panel's surfaces hide, decided as the PNG's ink
// shader decides it, so a PDF dashes a line exactly where the PNG does: the
// same depth (render::PanelDepth, from the GL renderer's own opaque pass),
// the same relative bias towards the eye for ink lying on a surface, the same
// farthest-within-a-pixel occluder so a silhouette is not hidden by its own
// surface, the same translucent layers in the same order. Along a segment,
// samples every half pixel classify it, and each switch is refined by
// bisection to 1/256 px (Cole & Finkelstein, "Two Fast
// Methods for High-Quality Line Visibility", IEEE TVCG 2010).
#pragma once

#include <algorithm>
#include <vector>

#include "draw/screen_shapes.h"
#include "render/renderer.h"

namespace geofig::vector {

enum class Seen {
  front,               // in front of every surface: drawn as it is
  behind_translucent,  // behind a translucent surface only: seen through it
  hidden,              // behind an opaque surface: in the item's hidden style
};

// How a point of ink is seen, and where it goes among the panel's translucent
// layers: `pass` -1 for hidden (drawn before every layer, over the opaque
// surfaces), k for drawn just before layer k (behind it: the PNG's ink pass
// between layers), the number of layers for in front of them all.
struct Sight {
  Seen seen;
  int pass;
  bool operator==(const Sight&) const = default;
};

// A stretch of a segment, by its parameters along it (0 at its start, 1 at its end).
struct Run {
  double t0, t1;
  Sight sight;
};

class DepthOracle {
 public:
  explicit DepthOracle(const render::PanelDepth& depth) : d_(depth) {}
  // The point at image pixel `px` with NDC depth `z_ndc`.
  // `lies_within`: eye depth it may lie behind a surface beyond the relative
  // bias and still be on it (a chord's sagitta, draw/chord_sag.h).
  Sight classify(const draw::Vec2& px, double z_ndc, double lies_within = 0) const;
  int layers() const { return int(d_.layers.size()); }

 private:
  double biased_window_depth(double z_ndc, double lies_within) const;
  float at(const std::vector<float>& depth, int x, int y) const;  // clamped to the viewport
  // The nearest translucent surface at a pixel, 1 where none (the PNG's nearest-layer depth).
  float nearest_translucent(int x, int y) const;
  // The farthest of depth(i, j) over the pixel x, y and its eight neighbours.
  template <class Depth>
  static float far_within_a_pixel(int x, int y, Depth depth) {
    float d = 0;
    for (int j = -1; j <= 1; ++j) {
      for (int i = -1; i <= 1; ++i) d = std::max(d, depth(x + i, y + j));
    }
    return d;
  }
  const render::PanelDepth& d_;
};

// The runs of the segment a-b, in order, covering [0, 1]; adjacent runs differ.
std::vector<Run> runs_along(const DepthOracle& oracle, const draw::ScreenPoint& a, const draw::ScreenPoint& b,
                            double lies_within = 0);

}  // namespace geofig::vector
