// Measures: a box (the solid parallelepiped of three spanning vectors), the
// angle between two vectors, two planes or a line and a plane, and a
// dimension line between two points, each able to show the number it
// measures: the volume det [a b c] (§ 2, the determinant as the signed volume
// of the parallelepiped of the columns), the angle, the distance.
#include "scene/item_kind.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "geometry/circle_arc.h"
#include "geometry/tolerance.h"
#include "scene/label_numbers.h"
#include "scene/style.h"

namespace geofig::scene {

namespace {

namespace g = geofig::geometry;
using namespace item_marks;

// `value:` of a measuring item: true (the number in the default format of
// labels), false, or a FORMAT as `{= … : FORMAT}` takes (`.2f`, `.3g`, `d`).
// With a `label` the text is "LABEL = VALUE"; `unit` (TeX) follows the number.
std::optional<LabelSpec> value_label(const Reader& r, const ItemContext& x, double value, const std::string& unit,
                                     bool shown_by_default) {
  const YAML::Node v = x.item["value"];
  bool shown = shown_by_default;
  std::string format;
  if (v) {
    const std::string w = r.word(v);
    const bool yes_or_no = w == "true" || w == "false" || w == "yes" || w == "no" || w == "on" || w == "off";
    shown = yes_or_no ? r.boolean(v) : true;
    if (!yes_or_no) format = w;
  }
  if (!shown) return x.c.label;
  Position at = r.at(v ? v : x.item);
  if (v && v.Tag() == "!") ++at.column;  // a quoted format: its text starts after the quote
  const std::string number = formatted_number(value, format, at) + unit;
  LabelSpec l = x.c.label ? *x.c.label : default_label("", x.c.placement);
  if (!x.c.label) l.at = at;
  l.text = x.c.label ? l.text + " = " + number : number;
  return l;
}

void add_text(ItemContext& x, const Vec3& at, const std::optional<LabelSpec>& label) {
  if (label) x.panel.texts.push_back(text_mark(at, *label, x.c.color));
}

// A line of the item, its label kept for a text of its own.
LineMark bare_line(std::vector<Vec3> pts, const Common& c, const StyleSpec& s) {
  LineMark l = line(std::move(pts), c, s);
  l.label.reset();
  return l;
}

// A vector of the item that must not be zero, refused at its node otherwise.
Vec3 nonzero_vector(const Reader& r, const YAML::Node& n, const char* what) {
  const Vec3 v = r.vector(n);
  if (!(v.norm() > g::kZeroLength)) r.fail(n, std::string(what) + " is the zero vector");
  return v;
}

// The parallelepiped {o + s a + t b + u c : s, t, u in [0, 1]} as a solid:
// six faces (translucent by default) and twelve edges inked over them, so the
// renderer's depth decides which edges are hidden, behind translucent faces too.
void build_box(ItemContext& x) {
  [[maybe_unused]] auto& [r, item, spec, kind, c, s, panel, figure, at] = x;
  r.check_keys(spec, {"origin", "span"}, "box");
  if (!spec["span"] || !spec["span"].IsSequence() || spec["span"].size() != 3) {
    r.fail(spec["span"] ? spec["span"] : spec, "a box is spanned by three vectors: span: [a, b, c]");
  }
  std::vector<Vec3> e;
  for (const auto& n : spec["span"]) e.push_back(nonzero_vector(r, n, "a spanning vector of the box"));
  const Vec3 o = spec["origin"] ? r.vector(spec["origin"]) : at;
  const double volume = e[0].dot(e[1].cross(e[2]));  // det [a b c]
  if (!(std::abs(volume) > g::kIndependenceTolerance * e[0].norm() * e[1].norm() * e[2].norm())) {
    char det[32];
    std::snprintf(det, sizeof det, "%.3g", volume);
    r.fail(spec["span"], std::string("the box is flat: its spanning vectors are dependent (det [a b c] = ") + det + ")");
  }
  const Color hue = c.has_color ? c.color : palette_color("lightblue");
  const Color face = with_alpha(hue, c.opacity.value_or(0.3));
  // The edges in a dark shade of the faces' colour, so that they read as the
  // same body's and stay visible over it; the label in that shade too.
  Common edge = c;
  edge.color = Color{0.45f * hue.r, 0.45f * hue.g, 0.45f * hue.b, 1};
  for (int i = 0; i < 3; ++i) {
    const Vec3& u = e[size_t(i)];
    const Vec3& v = e[size_t((i + 1) % 3)];
    const Vec3& w = e[size_t((i + 2) % 3)];
    for (const Vec3& corner : {o, Vec3(o + u)}) {  // the two faces across u, spanned by v and w
      SurfaceMark m;
      m.shape = Shape::parallelogram;
      m.origin = corner;
      m.u = v;
      m.v = w;
      m.color = face;
      m.lit = true;
      m.outline = false;  // the edges are the item's own lines
      panel.surfaces.push_back(m);
    }
    for (const Vec3& base : {o, Vec3(o + v), Vec3(o + w), Vec3(o + v + w)}) {
      LineMark l = bare_line({base, base + u}, edge, s);
      l.hidden_behind_translucent = true;
      panel.lines.push_back(l);
    }
  }
  if (auto l = value_label(r, x, volume, "", false)) panel.texts.push_back(text_mark(o + e[0] + e[1] + e[2], *l, edge.color));
}

// The two directions an angle item measures between, from `between: [u, v]`,
// `planes: [n1, n2]` (by their normals) or `line_plane: [d, n]`.
std::pair<Vec3, Vec3> angle_sides(const Reader& r, const YAML::Node& spec) {
  const char* ways[] = {"between", "planes", "line_plane"};
  const char* way = nullptr;
  for (const char* w : ways) {
    if (!spec[w]) continue;
    if (way) r.fail(spec[w], std::string("an angle is between two vectors, two planes or a line and a plane: give one of "
                                         "between, planes, line_plane, not both ") + way + " and " + w);
    way = w;
  }
  if (!way) r.fail(spec, "an angle needs between: [u, v], planes: [n1, n2] (their normals) or line_plane: [d, n]");
  const YAML::Node pair = spec[way];
  if (!pair.IsSequence() || pair.size() != 2) r.fail(pair, std::string(way) + " takes two vectors");
  const bool planes = std::string(way) == "planes", line_plane = std::string(way) == "line_plane";
  const Vec3 a = nonzero_vector(r, pair[0], planes ? "the first plane's normal" : line_plane ? "the line's direction" : "the first vector");
  const Vec3 b = nonzero_vector(r, pair[1], planes || line_plane ? "the plane's normal" : "the second vector");
  const double across = a.cross(b).norm() / (a.norm() * b.norm());  // sin of their angle
  if (planes) {
    // The planes' directions at a right angle to their common line l = n1 x n2
    // make the normals' angle: each is its normal turned a right angle about l.
    if (across <= g::kIndependenceTolerance) r.fail(pair, "the planes are parallel (their normals are): they make no angle");
    const Vec3 l = a.cross(b);
    return {l.cross(a), l.cross(b)};
  }
  if (line_plane) {
    // The angle of a line with a plane is the one with its projection onto the plane.
    const Vec3 n = b.normalized();
    const Vec3 in_plane = a - a.dot(n) * n;
    if (in_plane.norm() <= g::kIndependenceTolerance * a.norm()) {
      r.fail(pair, "the line is perpendicular to the plane: the angle is 90 degrees in every plane through the line "
                   "(a right_angle between the line and a direction of the plane marks it)");
    }
    if (across >= 1 - g::kIndependenceTolerance) r.fail(pair, "the line is parallel to the plane: the angle is 0");
    return {in_plane, a};
  }
  if (across <= g::kIndependenceTolerance) {
    r.fail(pair, a.dot(b) > 0 ? "the vectors are parallel: the angle is 0, there is no arc to draw"
                              : "the vectors are opposite: the angle is 180 degrees and its plane is not determined");
  }
  return {a, b};
}

// An angle mark at `at`: the arc from u to v in their plane, or the square of
// a right angle when the angle is 90 degrees (to 1e-9 rad), and its value in degrees.
void build_angle(ItemContext& x) {
  [[maybe_unused]] auto& [r, item, spec, kind, c, s, panel, figure, at] = x;
  r.check_keys(spec, {"between", "planes", "line_plane", "radius"}, "angle");
  const auto [u, v] = angle_sides(r, spec);
  const Vec3 normal = u.cross(v);
  const double angle = std::atan2(normal.norm(), u.dot(v));  // well conditioned near 0 and 90°, unlike acos
  double radius = 0.3 * std::min(u.norm(), v.norm());
  if (spec["radius"]) {
    radius = r.number(spec["radius"]);
    if (!(radius > 0)) r.fail(spec["radius"], "the radius of an angle mark is a positive length");
  }
  if (std::abs(angle - kPi / 2) <= 1e-9) {
    LineMark square = right_angle_mark(at, u, v, 0.7 * radius, c, s);
    square.label.reset();
    panel.lines.push_back(square);
  } else {
    const auto arc = g::circle_arc(at, normal.normalized(), u, radius, angle);
    if (!arc) r.fail(spec, arc.error().message);
    LineMark l = bare_line({}, c, s);
    l.arc = ArcPath{*arc, 0};
    panel.lines.push_back(l);
  }
  const Vec3 bisector = (u.normalized() + v.normalized()).normalized();
  add_text(x, at + 1.35 * radius * bisector, value_label(r, x, angle * 180 / kPi, "^\\circ", false));
}

// A dimension line between two points: the line moved by `offset` (its part
// across the measured line), extension lines from the points to it, ticks
// (or arrows, `ends: arrows`) at its ends, and the distance beside it.
void build_dimension(ItemContext& x) {
  [[maybe_unused]] auto& [r, item, spec, kind, c, s, panel, figure, at] = x;
  r.check_keys(spec, {"from", "to", "offset", "ends", "tick"}, "dimension");
  if (!spec["from"] || !spec["to"]) r.fail(spec, "a dimension line needs from and to, the two points it measures");
  const Vec3 a = r.vector(spec["from"]), b = r.vector(spec["to"]);
  const Vec3 d = b - a;
  const double length = d.norm();
  if (!(length > g::kZeroLength * std::max({1.0, a.norm(), b.norm()}))) {
    r.fail(spec, "the two points coincide: there is no distance to dimension");
  }
  const Vec3 along = d / length;
  Vec3 off = Vec3::Zero();
  if (spec["offset"]) {
    const Vec3 given = r.vector(spec["offset"]);
    off = given - given.dot(along) * along;
    if (given.norm() > g::kZeroLength && off.norm() <= g::kIndependenceTolerance * given.norm()) {
      r.fail(spec["offset"], "the offset is along the measured line: it moves the dimension line away from it, across it");
    }
  }
  bool arrows = false;
  if (spec["ends"]) {
    const std::string w = r.word(spec["ends"]);
    if (w != "ticks" && w != "arrows") r.fail(spec["ends"], "the ends of a dimension line are ticks or arrows");
    arrows = w == "arrows";
  }
  double tick = 0.035 * length;
  if (spec["tick"]) {
    tick = r.number(spec["tick"]);
    if (!(tick > 0)) r.fail(spec["tick"], "tick, the half length of an end tick, is a positive length");
  }
  const Vec3 A = a + off, B = b + off, middle = 0.5 * (A + B);
  Common thin = c;
  thin.width = c.width.value_or(0.5f);
  if (off.norm() > 0) {
    // Extension lines run from the points a little past the dimension line.
    const Vec3 past = std::min(0.25 * off.norm(), 0.06 * length) * off.normalized();
    panel.lines.push_back(bare_line({a, A + past}, thin, s));
    panel.lines.push_back(bare_line({b, B + past}, thin, s));
  }
  Common ink = c;
  ink.width = c.width.value_or(float(s.stroke_pt));
  if (arrows) {
    panel.arrows.push_back(arrow(middle, A, ink, s, std::nullopt));
    panel.arrows.push_back(arrow(middle, B, ink, s, std::nullopt));
  } else {
    panel.lines.push_back(bare_line({A, B}, ink, s));
    // Ticks at 45° in the plane of the line and its offset (any plane through
    // the line without one).
    Vec3 across = off.norm() > 0 ? Vec3(off.normalized()) : Vec3(along.cross(Vec3::UnitZ()));
    if (across.norm() < 0.5) across = along.cross(Vec3::UnitX());
    const Vec3 slant = tick * (along + across.normalized()).normalized();
    for (const Vec3& end : {A, B}) panel.lines.push_back(bare_line({end - slant, end + slant}, ink, s));
  }
  add_text(x, middle, value_label(r, x, length, "", true));
}

}  // namespace

std::vector<ItemKind> measure_kinds() {
  return {
      {"box", {"value", "label"}, build_box},
      {"angle", {"value", "label"}, build_angle},
      {"dimension", {"value", "label"}, build_dimension},
  };
}

}  // namespace geofig::scene
