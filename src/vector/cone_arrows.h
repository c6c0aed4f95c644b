// Cone arrows on a vector page as vector shapes: each lit part of the arrow
// (the shaft's cylinder, the head's cone, the caps that face the eye) as
// shapes filled with gradients whose colours are the mesh shader's lit
// colours (render/mesh_lighting.h), so they look as the PNG's at the
// figure's size and stay smooth at any zoom. Such an arrow keeps its place in
// the GL renderer's depth (rendered into it without colour), so the ink and
// the translucent surfaces it hides are decided as before; it is painted
// where its pixels of the opaque image would be, and the pixels where another
// surface lies in front of it are cut away, as the PNG's depth test does.
#pragma once

#include <vector>

#include "draw/draw_list.h"
#include "draw/seen_figure.h"
#include "render/renderer.h"
#include "vector/flat_fills.h"
#include "vector/ink_pieces.h"

typedef struct _cairo cairo_t;

namespace geofig::vector {

// A lit part of an arrow on screen, as the lines across it: the k-th from
// a[k] to b[k] (image pixels), with the shader's lit colours at its two ends;
// between two lines the colour goes over linearly. A flat cap is one colour:
// its rim in `b`, its colour a_color[0].
struct ShadedStrip {
  std::vector<draw::Vec2> a, b;
  std::vector<draw::Rgba> a_color, b_color;
  bool flat = false;
};

// One arrow: its parts in painting order (each part of a convex body drawn
// where it faces the eye; the part nearer the eye last), and the pixels
// it may cover (`clip`, empty: all) once the surfaces in front of it are known.
struct ConeArrowShape {
  size_t mesh = 0;  // its mesh: ViewGeometry::arrow_meshes[mesh]
  double depth = 0; // mean NDC depth, for painting the arrows far to near
  std::vector<ShadedStrip> parts;
  std::vector<PixelSpan> clip;
};

// Whether the figure's cone arrows go on its vector pages as shapes: not when
// the scene asks for surfaces as images, nor when an opaque one reaches
// behind the eye (it would fill the view); only opaque arrows are shapes, a
// translucent one stays in its layer.
bool cone_arrows_as_shapes(const draw::SeenFigure& figure);

// Each panel's opaque cone arrows as shapes, far to near.
std::vector<std::vector<ConeArrowShape>> plan_cone_arrows(const draw::SeenFigure& figure);

// Cuts away from each arrow the pixels where its panel's opaque depth shows
// a surface nearer than the arrow (and than every arrow painted after it,
// which covers it there anyway): another body, or an arrow painted before it
// that passes in front of it.
void clip_cone_arrows(std::vector<std::vector<ConeArrowShape>>& arrows, const draw::SeenFigure& figure,
                      const render::SurfaceLayers& layers);

// Where a flat fill is cut away on whole pixels because an arrow lies in
// front of it (a vector lying in the glass plane): the cut pixels beside the
// arrow and the arrows there (FlatFill::beside_arrows), where the fill is
// painted again outside the arrows' outlines, so the arrow's smooth edge and
// not whole pixels bound it (at 1200 dpi the pixels showed as a staircase of
// paper between the fill and the arrow).
void cut_fills_at_cone_arrows(const std::vector<std::vector<ConeArrowShape>>& arrows,
                              std::vector<std::vector<FlatFill>>& fills, const draw::SeenFigure& figure,
                              const render::SurfaceLayers& layers);

// Narrows the clip to what lies outside the arrow's outline (within `box`,
// which holds the arrow).
void clip_outside_cone_arrow(cairo_t* cr, const ConeArrowShape& arrow, const render::PixelRect& box);

// Paints the arrows, in their order: on a PDF each part as one mesh
// gradient, a patch between each two lines (exact, no seams); SVG has no mesh
// gradients, so there each part is bands of linear gradients, as few as
// follow the light within half a level.
void draw_cone_arrows(cairo_t* cr, const std::vector<ConeArrowShape>& arrows);

}  // namespace geofig::vector
