#include "render/ink_builder.h"


#include <algorithm>
#include <cmath>

#include "draw/chord_sag.h"
#include "draw/look.h"
#include "draw/paint_order.h"
#include "draw/whole_mark.h"

namespace geofig::render {

using draw::Vec2;
using draw::Vec3;
using draw::Vec4;

double hidden_style(draw::HiddenStyle h, bool behind_translucent) {
  return double(int(h) + (behind_translucent ? kHiddenBehindTranslucent : 0));
}

namespace {
constexpr double kAaMargin = 1.5;  // pixels beyond the shape, for the coverage ramp

void set4(float* d, double a, double b, double c, double e) {
  d[0] = float(a);
  d[1] = float(b);
  d[2] = float(c);
  d[3] = float(e);
}
void set3(float* d, double a, double b, double c) {
  d[0] = float(a);
  d[1] = float(b);
  d[2] = float(c);
}
void set_color(float* d, const draw::Rgba& c) { set4(d, c.r, c.g, c.b, c.a); }
// The vertex's four dash lengths in pixels, read as every back end reads them (draw/look.h).
void set_dash(float* d, const draw::DashPattern& pattern, double px_per_pt) {
  const std::vector<double> px = draw::look::dash_px(pattern, px_per_pt);
  for (size_t i = 0; i < px.size(); ++i) d[i] = float(px[i]);
}
}  // namespace

void InkBuilder::quad(const Vec2& lo, const Vec2& hi, double z, const InkVertex& proto) {
  const Vec2 corners[6] = {{lo.x(), lo.y()}, {hi.x(), lo.y()}, {hi.x(), hi.y()},
                           {lo.x(), lo.y()}, {hi.x(), hi.y()}, {lo.x(), hi.y()}};
  for (const Vec2& c : corners) {
    InkVertex v = proto;
    set3(v.pixel, c.x(), c.y(), std::clamp(z, -0.999999, 0.999999));
    vertices_.push_back(v);
  }
}

void InkBuilder::segment_quad(const draw::ScreenPoint& a, const draw::ScreenPoint& b, double hw, double arc0, const float style[4],
                              const float color[4], const float dash[4], double lies_within, const float* whole) {
  InkVertex proto{};
  set4(proto.geom0, a.xy.x(), a.xy.y(), b.xy.x(), b.xy.y());
  // geom1.w: how much farther than the relative bias the segment may lie
  // behind a surface and still be on it (draw/chord_sag.h), in eye depth.
  set4(proto.geom1, arc0, a.z, b.z, lies_within);
  std::copy(style, style + 4, proto.style);
  std::copy(color, color + 4, proto.color);
  std::copy(dash, dash + 4, proto.dash);
  if (whole) std::copy(whole, whole + 4, proto.whole);
  // An oriented quad around the segment, extended by the half width and the
  // anti-aliasing margin on every side (the capsule's round ends fit inside).
  Vec2 d = b.xy - a.xy;
  const double len = d.norm();
  d = len > 1e-9 ? Vec2(d / len) : Vec2(1, 0);
  const Vec2 n(-d.y(), d.x());
  const double e = hw + kAaMargin;
  const Vec2 p0 = a.xy - d * e - n * e, p1 = b.xy + d * e - n * e, p2 = b.xy + d * e + n * e, p3 = a.xy - d * e + n * e;
  const Vec2 corners[6] = {p0, p1, p2, p0, p2, p3};
  const double zs[6] = {a.z, b.z, b.z, a.z, b.z, a.z};
  for (int i = 0; i < 6; ++i) {
    InkVertex v = proto;
    set3(v.pixel, corners[i].x(), corners[i].y(), std::clamp(zs[i], -0.999999, 0.999999));
    vertices_.push_back(v);
  }
}

// A stroke's vertex attributes: its style, colour and dashes; returns its half width in pixels.
double InkBuilder::stroke_attributes(float width_pt, const draw::Rgba& color, const draw::DashPattern& dash, double hidden,
                                     int object_id, float style[4], float col[4], float dsh[4]) const {
  const double hw = 0.5 * width_pt * px_per_pt_;
  set4(style, double(InkKind::stroke), hw, hidden, object_id);
  set_color(col, color);
  std::fill(dsh, dsh + 4, 0.0f);
  set_dash(dsh, dash, px_per_pt_);
  return hw;
}

void InkBuilder::stroke_path(const std::vector<Vec3>& pts, bool closed, float width_pt, const draw::Rgba& color,
                             const draw::DashPattern& dash, double hidden, int object_id) {
  if (pts.size() < 2) return;
  const size_t start = vertices_.size();
  float style[4], col[4], dsh[4];
  const double hw = stroke_attributes(width_pt, color, dash, hidden, object_id, style, col, dsh);
  double arc = 0;
  const size_t n = closed ? pts.size() : pts.size() - 1;
  const std::vector<double> sags = draw::chord_sags(pts, closed);
  for (size_t i = 0; i < n; ++i) {
    draw::ScreenPoint a, b;
    if (!draw::project_segment(view_, pts[i], pts[(i + 1) % pts.size()], a, b)) continue;
    segment_quad(a, b, hw, arc, style, col, dsh, sags[i]);
    arc += (b.xy - a.xy).norm();
  }
  close_primitive(start, object_id, color);
}

// A mark drawn as a whole: each segment carries the path's other point, so
// the shader samples the whole path (draw/whole_mark.h).
void InkBuilder::whole_mark(const draw::WholeMarkPath& path, const draw::Polyline& l, int object_id) {
  const size_t start = vertices_.size();
  float style[4], col[4], dsh[4];
  const double hw = stroke_attributes(l.width_pt, l.color, l.dash, hidden_style(l.hidden, l.hidden_behind_translucent),
                                      object_id, style, col, dsh);
  const std::vector<draw::ScreenPoint>& p = path.points;
  double arc = 0;
  for (size_t i = 0; i + 1 < p.size(); ++i) {
    float whole[4];
    if (p.size() == 2) set4(whole, 0, 0, 0, 3);
    else if (i == 0) set4(whole, p[2].xy.x(), p[2].xy.y(), p[2].z, 1);
    else set4(whole, p[0].xy.x(), p[0].xy.y(), p[0].z, 2);
    segment_quad(p[i], p[i + 1], hw, arc, style, col, dsh, 0, whole);
    arc += (p[i + 1].xy - p[i].xy).norm();
  }
  close_primitive(start, object_id, l.color);
}

void InkBuilder::polyline(const draw::Polyline& l) { polyline(l, l.object_id); }
void InkBuilder::polyline(const draw::Polyline& l, int object_id) {
  const size_t first = ranges_.size();
  if (const auto path = draw::whole_mark_path(l, view_)) whole_mark(*path, l, object_id);
  else stroke_path(l.points, l.closed, l.width_pt, l.color, l.dash, hidden_style(l.hidden, l.hidden_behind_translucent),
                   object_id);
  for (size_t i = first; i < ranges_.size(); ++i) ranges_[i].group = draw::look::paint_group(l);
}

void InkBuilder::point(const draw::Point& p) {
  const Vec4 c = view_.world_to_clip * Vec4(p.position.x(), p.position.y(), p.position.z(), 1.0);
  if (c.z() + c.w() < 0) return;
  const Vec3 q = view_.clip_to_pixel(c);
  const double r = p.radius_pt * px_per_pt_;
  InkVertex v{};
  set4(v.geom0, q.x(), q.y(), r, p.hollow ? p.ring_pt * px_per_pt_ : 0.0);
  // The hidden test reads geom1.x: the depth the dot is decided at, as a whole at its centre.
  set4(v.geom1, draw::point_decision_depth(p, camera_, view_, px_per_pt_), 0, 0, 0);
  set4(v.style, double(InkKind::point), r, hidden_style(p.hidden, p.hidden_behind_translucent), p.object_id);
  set_color(v.color, p.color);
  const double e = r + kAaMargin;
  const size_t start = vertices_.size();
  quad(q.head<2>() - Vec2(e, e), q.head<2>() + Vec2(e, e), q.z(), v);
  close_primitive(start, p.object_id, p.color);
}

void InkBuilder::flat_arrow(const draw::Arrow& a) {
  const auto shape = draw::flat_arrow_shape(a, view_, px_per_pt_);
  if (!shape) return;
  const size_t start = vertices_.size();
  float style[4], col[4], dsh[4] = {0, 0, 0, 0};
  set4(style, double(InkKind::stroke), 0.5 * a.shaft_width_pt * px_per_pt_, hidden_style(a.hidden, a.hidden_behind_translucent), a.object_id);
  set_color(col, a.color);
  set_dash(dsh, a.dash, px_per_pt_);
  if (shape->has_shaft) segment_quad(shape->from, shape->shaft_end, style[1], 0, style, col, dsh);
  // Head: a triangle, tip exactly at `to`.
  const Vec2 p0 = shape->tip.xy, p1 = shape->base_left, p2 = shape->base_right;
  InkVertex v{};
  set4(v.geom0, p0.x(), p0.y(), p1.x(), p1.y());
  // The hidden test reads geom1.z: the depth the head is decided at, as a whole at its centroid.
  set4(v.geom1, p2.x(), p2.y(), shape->head_centroid.z, 0);
  set4(v.style, double(InkKind::triangle), 0, hidden_style(a.hidden, a.hidden_behind_translucent), a.object_id);
  set_color(v.color, a.color);
  const Vec2 lo = p0.cwiseMin(p1).cwiseMin(p2) - Vec2(kAaMargin, kAaMargin);
  const Vec2 hi = p0.cwiseMax(p1).cwiseMax(p2) + Vec2(kAaMargin, kAaMargin);
  quad(lo, hi, shape->tip.z, v);
  close_primitive(start, a.object_id, a.color);
}

std::vector<InkBuilder::Range> InkBuilder::painters_order() const {
  std::vector<draw::look::PaintGroup> groups;
  std::vector<double> depths;
  std::vector<size_t> items;
  for (const Range& r : ranges_) {
    double z = 0;
    for (size_t i = r.begin; i < r.end; ++i) z += vertices_[i].pixel[2];
    groups.push_back(r.group);
    depths.push_back(z / double(r.end - r.begin));
    items.push_back(r.item);
  }
  std::vector<Range> out;
  out.reserve(ranges_.size());
  for (size_t i : draw::paint_order(groups, depths, items, painted_over_)) out.push_back(ranges_[i]);
  return out;
}

std::vector<InkVertex> InkBuilder::sorted_vertices() const {
  std::vector<InkVertex> out;
  out.reserve(vertices_.size());
  for (const Range& r : painters_order()) out.insert(out.end(), vertices_.begin() + long(r.begin), vertices_.begin() + long(r.end));
  return out;
}

InkSchedule InkBuilder::schedule() const {
  // The pixels the vertices [begin, end) reach, whole pixels all round.
  const auto box_of = [&](size_t begin, size_t end) {
    double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
    for (size_t i = begin; i < end; ++i) {
      x0 = std::min(x0, double(vertices_[i].pixel[0]));
      y0 = std::min(y0, double(vertices_[i].pixel[1]));
      x1 = std::max(x1, double(vertices_[i].pixel[0]));
      y1 = std::max(y1, double(vertices_[i].pixel[1]));
    }
    return PixelRect{int(std::floor(x0)), int(std::floor(y0)), int(std::ceil(x1)) + 1, int(std::ceil(y1)) + 1};
  };
  std::vector<InkPrimitive> prims;
  for (const Range& r : painters_order()) {
    InkPrimitive p{r.begin, r.end, r.object_id, r.color, box_of(r.begin, r.end), {}};
    for (size_t q = r.begin; q < r.end; q += 6) p.quad_boxes.push_back(box_of(q, q + 6));
    prims.push_back(std::move(p));
  }
  // Of no object (0), a primitive is an item alone.
  int alone = 0;
  for (InkPrimitive& p : prims) if (p.item == 0) p.item = --alone;
  return schedule_ink(vertices_, prims);
}

}  // namespace geofig::render
