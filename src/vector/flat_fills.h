// The flat surfaces of one colour (unlit, translucent, every vertex on one
// plane: planes, discs, polygons) that a vector page draws as vector fills
// rather than as pixels of the surface images: crisp at any zoom, and small.
// Such a surface keeps its place in the GL renderer's depth (it is rendered
// with no colour, so the ink behind it is still decided by it), and its fill
// goes where its colour would have gone: just after the translucent layer it
// is (when nothing else translucent lies over it on screen, the look is the
// same as the image's), or, forced, after all of the panel's layers, back to
// front. Where an opaque surface is in front of it, the fill is cut away on
// whole pixels, as the PNG's peel cuts it.
#pragma once

#include <array>
#include <vector>

#include "draw/draw_list.h"
#include "draw/seen_figure.h"
#include "render/pixel_rect.h"
#include "render/renderer.h"
#include "vector/ink_pieces.h"

namespace geofig::vector {

struct FlatFill {
  draw::Rgba color;
  std::vector<std::array<draw::Vec2, 3>> triangles;  // image pixels, each counter-clockwise on screen
  std::vector<PixelSpan> clip;                       // empty: none is hidden
  int pass = 0;                                      // after this translucent layer; kAfterLayers: after all
  double depth = 0;                                  // mean NDC depth, for painting forced fills back to front
  std::array<draw::Vec3, 3> plane;                   // three of its points on screen: pixel x, y and NDC depth
  // Where the surface lies in its panel's DrawList: panel.surfaces[index]
  // (surface) or panel.meshes[index].
  bool surface = true;
  size_t index = 0;
  // Where it is cut away on whole pixels beside the opaque cone arrows in
  // front of it (a vector lying in the glass plane), it is painted again on
  // those pixels (`beside_arrows`) outside the outlines of those arrows (their
  // panel's cone arrows `arrows`, vector/cone_arrows.h): bounded by the
  // arrows' own smooth edges, not by whole pixels. A PDF only: rsvg drew the
  // fill over the arrow through those clips, so an SVG keeps `clip`.
  std::vector<PixelSpan> beside_arrows;
  std::vector<size_t> arrows;
  std::vector<PixelSpan> clip_off_arrows;  // `clip` but those pixels, where it is painted so (PDF)
};

inline constexpr int kAfterLayers = 1 << 20;

// The flat surfaces of each panel that are to be fills (by the list's
// vector_surfaces), before the surfaces are rendered: `pass` and `clip` are
// not known yet.
std::vector<std::vector<FlatFill>> plan_flat_fills(const draw::SeenFigure& figure);

// The figure with those surfaces rendered without colour (alpha 0: they stay
// in the depth of the translucent layers, and out of their images).
draw::SeenFigure without_fill_colours(const draw::SeenFigure& figure, const std::vector<std::vector<FlatFill>>& fills);

// Completes each fill from its panel's rendered depth: its pass (the layer
// its depth is found in, for a fill alone on screen) and the pixels where an
// opaque surface hides it.
void place_flat_fills(std::vector<std::vector<FlatFill>>& fills, const render::SurfaceLayers& layers);

// The pixels a fill's clip is decided over: its box on screen and two pixels
// around it (the PNG's anti-aliasing), within the viewport.
render::PixelRect fill_pixels(const FlatFill& f, const draw::Viewport& viewport);

}  // namespace geofig::vector
