// What a panel's opaque surfaces hide, for what reasons about ink without
// drawing it (label placement, geofig lint): the nearest opaque surface's
// depth at each pixel, rasterised from the view's own meshes (the
// surfaces as tessellated for the view, draw/view_tessellation.h), and ink
// decided against it by the rule every back end follows (draw/look.h): ink
// is hidden where its eye depth is more than kInkDepthBias of itself behind
// the surface, the surface taken at its farthest within one pixel, so an
// outline along its own body's silhouette stays seen and the outline of the
// body's far side is not. A reader sees what the renderers draw: a hidden
// part in the `hide` style is not there, a dashed one is its dashes, a faded
// one is faint ink.
#pragma once

#include <vector>

#include "draw/draw_list.h"
#include "draw/screen_shapes.h"
#include "draw/view_tessellation.h"

namespace geofig::draw {

class OpaqueDepth {
 public:
  // The opaque surfaces of `panel` as `seen` has them: its surfaces and its
  // meshes of full opacity (cone arrows, whose own ink is their shading, left out).
  OpaqueDepth(const Panel& panel, const ViewGeometry& seen);

  // No opaque surface in the panel: nothing is hidden.
  bool empty() const { return depth_.empty(); }
  // Whether ink at image pixel `px` with NDC depth `z_ndc` is behind an opaque surface.
  bool hides(const Vec2& px, double z_ndc) const;

 private:
  void add(const Mesh& mesh);
  double eye_depth(double z_ndc) const;
  float at(int x, int y) const;  // NDC depth at a pixel of the viewport, clamped to it; 1: no surface
  ViewTransform view_;
  double near_ = 0.1, far_ = 100;
  bool orthographic_ = false;
  std::vector<float> depth_;  // rows top down, over the viewport
};

}  // namespace geofig::draw
