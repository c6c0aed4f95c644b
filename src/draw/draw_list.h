// The DrawList: everything a figure shows, in world coordinates, with its
// cameras and panels. The renderer reads this and nothing else.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "draw/camera.h"
#include "draw/primitives.h"

namespace geofig::draw {

struct Panel {
  Viewport viewport;           // pixels of the image this panel covers
  Camera camera;
  std::vector<Surface> surfaces;  // drawn before the meshes, in this order
  std::vector<Mesh> meshes;
  std::vector<Polyline> polylines;
  std::vector<Arc> arcs;
  std::vector<Arrow> arrows;
  std::vector<Point> points;
  std::vector<Label> labels;
};

// How a vector back end draws the flat surfaces that are all of one colour
// (unlit, translucent planes, discs, polygons): as vector fills where that
// looks the same as the image (nothing else translucent over them on
// screen), as images always, or as fills always (painted back to front where
// they overlap: intersecting ones are approximated).
enum class VectorSurfaces { automatic, images, fills };

struct DrawList {
  int width_px = 1600, height_px = 1200;
  double dpi = 300;
  Rgba background = kWhite;    // alpha < 1: a see-through paper (PNG alpha)
  std::optional<double> crop_margin_px;  // set: the image is cut to what is drawn, with this margin
  bool crop_keeps_width = false;         // the cut takes only rows: a figure as wide as the page asked
  // Its alternative text, for a reader who cannot see it: a title (the
  // figure's alt) and the whole description (with each panel's); written
  // into each file (PNG Description, SVG <title> and <desc>, PDF Title and
  // Subject). Empty: none given.
  std::string alt_title, alt_description;
  VectorSurfaces vector_surfaces = VectorSurfaces::automatic;
  std::vector<Panel> panels;
  // What each object_id stands for, in words a report can show ("vector at
  // scenes/x.yaml:14:5", "label \\vec{b}_2"); ids not listed have no name.
  std::map<int, std::string> object_names;
  // Where each object's item (a label's string) stands in its scene file,
  // "file:line:col", for findings that point the author at it (geofig lint).
  std::map<int, std::string> object_at;
  // A label of an item (a vector's, a frame's origin label): where that item
  // stands, "file:line:col", so lint can tell the item's own ink from others'.
  std::map<int, std::string> label_items;
};

// Points -> pixels at the list's dpi.
inline double points_to_pixels(double pt, double dpi) { return pt * dpi / 72.0; }

// A panel covering the whole image.
Panel full_image_panel(const DrawList& list, const Camera& camera);

// n panels side by side, left to right, equal widths.
std::vector<Viewport> side_by_side(int width_px, int height_px, int n);

// n panels in rows of `columns` (the last row may be shorter), left to right
// and top to bottom, rows of equal height; columns >= n is side_by_side. Each
// panel's width is its share of its row: its weight over the row's (empty
// cells of a short last row weigh 1); no weights, or all 1, is equal cells.
std::vector<Viewport> panel_grid(int width_px, int height_px, int n, int columns,
                                 const std::vector<double>& weights = {});

}  // namespace geofig::draw
