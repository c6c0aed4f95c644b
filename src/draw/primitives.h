// The primitives of a DrawList: plain data in world coordinates, no GL.
// Sizes of strokes, arrowheads, points and labels are in points (1/72 inch),
// so they follow the figure's dpi and not the scene's scale.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "base/outline.h"
#include "draw/camera.h"
#include "draw/color.h"

namespace geofig::draw {

// How the parts of a primitive hidden behind an opaque surface are drawn.
// Parts behind a translucent surface are not hidden: they show through it.
enum class HiddenStyle { hide, dashed, faded, on_top };

// A dash pattern in points: on, off, on, off...; empty = solid.
using DashPattern = std::vector<float>;

// How a stroke looks, whatever its path.
struct StrokeStyle {
  float width_pt = 0.8f;
  Rgba color = kBlack;
  DashPattern dash;
  HiddenStyle hidden = HiddenStyle::dashed;
  // The parts behind translucent surfaces too are drawn in the hidden style
  // (a line through a glass plane dashed where it is behind it).
  bool hidden_behind_translucent = false;
  int object_id = 0;
};

// A head at the end of a curve (an arc, a polyline): aligned with the curve
// over the head's own length on screen and with the stroke ending under it,
// so no straight spur shows beside a curved line (draw/view_tessellation.h).
// Heads may also stand inside the curve, their tips at fractions of its length
// in the world (a direction of travel marked halfway along), the stroke
// running on through them.
struct CurveHead {
  bool at_end = false;
  float length_pt = 7.0f, width_pt = 4.5f;
  std::vector<double> at_fractions;  // in (0, 1): tips at these fractions of the length
  bool any() const { return at_end || !at_fractions.empty(); }
};

struct Polyline : StrokeStyle {
  std::vector<Vec3> points;
  bool closed = false;
  CurveHead head;
  // A mark that reads as one thing (a right-angle square, two or three
  // points, open): drawn hidden or seen as a whole by how much of it is
  // hidden, never switching style inside (draw/whole_mark.h).
  bool whole = false;
  // A surface's own outline (its silhouette and boundary edges): painted
  // before the other ink of its pass (draw::look::PaintGroup).
  bool surface_outline = false;
};

// A circular arc, analytic: center + radius (cos t from + sin t axis x from)
// for t from 0 to angle (eq. 7.12 of the notes). Each back end samples it for
// its view (draw/view_tessellation.h), so it stays round at any size.
struct Arc : StrokeStyle {
  Vec3 center = Vec3::Zero();
  Vec3 axis = Vec3::UnitZ();   // unit
  Vec3 from = Vec3::UnitX();   // unit, perpendicular to axis
  double radius = 1, angle = 0;
  int segments = 0;            // samples along the arc; 0: from its size on screen
  CurveHead head;
};

enum class ArrowHead { flat, cone };

// A bound vector drawn from `from` to `to`; the tip is exactly at `to`.
// Flat: line art, a stroked shaft and a filled triangular head, sizes in
// points. Cone: shaded 3D, a cylinder shaft and a cone head; sizes in points
// too unless `world_units` is set (a workload may fix them in the world).
struct Arrow {
  Vec3 from = Vec3::Zero(), to = Vec3::Zero();
  ArrowHead head = ArrowHead::flat;
  float shaft_width_pt = 1.0f;  // flat: stroke width; cone: shaft diameter
  float head_length_pt = 7.0f;
  float head_width_pt = 4.5f;   // full width of the head at its base
  bool world_units = false;     // cone only: the three sizes above are world lengths
  DashPattern dash;             // flat only: the shaft's dashes (a construction vector)
  bool head_only = false;       // flat only: no shaft (the head of a curve, which is its shaft)
  Rgba color = kBlack;
  HiddenStyle hidden = HiddenStyle::dashed;
  bool hidden_behind_translucent = false;  // as StrokeStyle's
  int object_id = 0;
};

struct Point {
  Vec3 position = Vec3::Zero();
  float radius_pt = 2.0f;
  Rgba color = kBlack;
  bool hollow = false;          // a ring of stroke width `ring_pt` with a white inside
  float ring_pt = 0.8f;
  HiddenStyle hidden = HiddenStyle::faded;
  bool hidden_behind_translucent = false;  // as StrokeStyle's
  int object_id = 0;
};

enum class Shading { unlit, flat, lit };

// How a surface looks, whatever its shape.
struct SurfaceStyle {
  Rgba color{0.6f, 0.7f, 0.85f, 1.0f};  // a < 1: translucent, correct in any order
  Shading shading = Shading::lit;
  bool outline = false;              // draw silhouette and boundary edges as strokes
  float outline_width_pt = 0.6f;
  Rgba outline_color = kBlack;
  HiddenStyle outline_hidden = HiddenStyle::hide;
  int object_id = 0;
};

struct Mesh : SurfaceStyle {
  std::vector<Vec3> positions;
  std::vector<Vec3> normals;         // per vertex; empty = face normals
  std::vector<uint32_t> indices;     // triangles
  // Part of the boundary of a convex body (a sphere, a cone, a plane patch):
  // any line of sight meets it at most once facing the eye and once facing
  // away, so a translucent one needs no general depth peeling.
  bool convex = false;
};

enum class SurfaceShape { parallelogram, sphere, hemisphere, disc, cylinder_band, cone };

// A surface the figure names by its shape, analytic: tessellated for its size
// on screen (draw/view_tessellation.h), or drawn exactly by a back end that can.
struct Surface : SurfaceStyle {
  SurfaceShape shape = SurfaceShape::sphere;
  Vec3 origin = Vec3::Zero(), u = Vec3::UnitX(), v = Vec3::UnitY();  // parallelogram: a corner and two sides
  Vec3 center = Vec3::Zero();  // sphere, hemisphere, disc, band: the centre; cone: the apex
  Vec3 axis = Vec3::UnitZ();   // hemisphere: towards its pole; disc: normal; band, cone: the axis
  double radius = 1;           // cone: at height z1 above the apex
  double z0 = 0, z1 = 1;       // band: its heights along the axis; cone: its height z1
};

// Where a label sits relative to its anchor's projected point.
enum class Anchor { center, above, below, left, right, above_left, above_right, below_left, below_right };

// One glyph of a typeset label: the font file it comes from (and the face in
// it), its glyph id, the em it is set at, its pen position in the bitmap's
// pixels (y down from the top-left), and the characters it stands for in
// plain text ("x" for a math italic x; empty for a mark such as an accent).
struct LabelGlyph {
  std::string font_file;
  int face_index = 0;
  uint32_t glyph = 0;
  double size_px = 0;
  double x = 0, y = 0;
  std::string text;
};

// A typeset label: coverage in [0, 255], rows top to bottom; the baseline and
// the ink box are in bitmap pixels, for placement and for tests.
struct LabelBitmap {
  int width = 0, height = 0;
  int baseline = 0;  // pixel row of the baseline, from the top
  std::vector<uint8_t> coverage;
  // The same ink as outlines in the bitmap's pixels (y down from its
  // top-left), for vector output; empty for a label given as coverage only.
  base::Outline outline;
  // Where the typesetter's pen started on the baseline (a column of the
  // bitmap) and how far it moved: the formula's width, in pixels. An overlay
  // whose labels another program sets (LaTeX) anchors them by these.
  int pen_x = 0;
  double advance_px = 0;
  // The glyphs as set, for vector output that writes labels as text in the
  // fonts themselves; empty for a label given as coverage only.
  std::vector<LabelGlyph> glyphs;
  // The label's rules (fraction bars, overlines) alone, as in `outline`:
  // what such output draws as paths beside the glyphs.
  base::Outline rules;
};

struct Label {
  std::string text;            // the source string, for dumps and reports
  Vec3 anchor = Vec3::Zero();  // world point (or pixel position if `in_pixels`)
  bool in_pixels = false;      // anchor.x(), anchor.y() are image pixels (panel tags)
  Anchor placement = Anchor::above_right;
  float offset_pt = 3.0f;
  LabelBitmap bitmap;
  Rgba color = kBlack;
  float halo_pt = 1.5f;        // white halo so the label stays legible over strokes
  int object_id = 0;
  // `placement` is the preferred side: the label may go to another where it
  // touches no ink (draw/label_placement.h). Not for centred labels and tags.
  bool movable = false;
};

}  // namespace geofig::draw
