#include "draw/screen_ink.h"

#include <algorithm>
#include <cmath>

#include "draw/screen_shapes.h"

namespace geofig::draw {

void InkStroke::add(const Vec2& a, const Vec2& b) {
  segments.push_back({a, b});
  for (const Vec2& p : {a, b}) {
    x0 = std::min(x0, p.x() - half_width); y0 = std::min(y0, p.y() - half_width);
    x1 = std::max(x1, p.x() + half_width); y1 = std::max(y1, p.y() + half_width);
  }
}

double InkStroke::distance(const Vec2& p) const {
  double d = 1e300;
  for (const auto& [a, b] : segments) d = std::min(d, distance_to_segment(p.x(), p.y(), a, b));
  return d;
}

PanelInk panel_ink(const Panel& panel, const ViewGeometry& seen, double px_per_pt) {
  PanelInk ink;
  const Viewport& v = panel.viewport;
  const auto inside = [&](const Vec2& p) {
    return p.x() >= v.x - 0.5 && p.y() >= v.y - 0.5 && p.x() <= v.x + v.width + 0.5 && p.y() <= v.y + v.height + 0.5;
  };
  const auto cut = [&](int id) {
    if (std::find(ink.cut.begin(), ink.cut.end(), id) == ink.cut.end()) ink.cut.push_back(id);
  };
  const LineArt art = line_art(panel, seen);
  for (const Polyline* l : art.strokes) {
    InkStroke s;
    s.half_width = 0.5 * l->width_pt * px_per_pt;
    s.color = l->color;
    s.object_id = l->object_id;
    s.band = l->color.a < 0.5f && l->width_pt > 2.5f;
    const size_t n = l->closed ? l->points.size() : l->points.size() - (l->points.empty() ? 0 : 1);
    for (size_t i = 0; i < n; ++i) {
      ScreenPoint a, b;
      if (!project_segment(seen.view, l->points[i], l->points[(i + 1) % l->points.size()], a, b)) continue;
      s.add(a.xy, b.xy);
      if (!inside(a.xy) || !inside(b.xy)) cut(l->object_id);
    }
    if (!s.segments.empty()) ink.strokes.push_back(std::move(s));
  }
  // A cone arrow's silhouette is, near enough, the flat arrow of its sizes.
  std::vector<Arrow> cones;
  for (const Arrow& a : panel.arrows) {
    if (a.head != ArrowHead::cone) continue;
    Arrow flat = a;
    flat.head = ArrowHead::flat;
    if (a.world_units) {  // sizes in the world: in points where the tip is
      const double pt_per_unit = pixels_per_unit(panel.camera, v, a.to) / px_per_pt;
      flat.shaft_width_pt = float(a.shaft_width_pt * pt_per_unit);
      flat.head_length_pt = float(a.head_length_pt * pt_per_unit);
      flat.head_width_pt = float(a.head_width_pt * pt_per_unit);
    }
    cones.push_back(flat);
  }
  std::vector<const Arrow*> arrows = art.arrows;
  for (const Arrow& a : cones) arrows.push_back(&a);
  for (const Arrow* a : arrows) {
    const auto shape = flat_arrow_shape(*a, seen.view, px_per_pt);
    if (!shape) continue;
    InkStroke s;
    s.half_width = 0.5 * a->shaft_width_pt * px_per_pt;
    s.color = a->color;
    s.object_id = a->object_id;
    if (shape->has_shaft) s.add(shape->from.xy, shape->shaft_end.xy);
    s.add(shape->tip.xy, shape->base_left);
    s.add(shape->base_left, shape->base_right);
    s.add(shape->base_right, shape->tip.xy);
    for (const Vec2& p : {shape->from.xy, shape->tip.xy}) {
      if (!inside(p)) cut(a->object_id);
    }
    ink.strokes.push_back(std::move(s));
  }
  for (const Point* p : art.points) {
    const Vec2 q = pixel_of(panel.camera, panel.viewport, p->position);
    if (!inside(q)) cut(p->object_id);
    InkStroke s;
    s.half_width = p->radius_pt * px_per_pt;
    s.color = p->color;
    s.object_id = p->object_id;
    s.point = true;
    s.add(q, q);
    ink.strokes.push_back(std::move(s));
  }
  return ink;
}

Vec2 label_origin(const Label& l, const Vec2& a, double px_per_pt) {
  const double w = l.bitmap.width, h = l.bitmap.height, off = l.offset_pt * px_per_pt;
  // Offsets along the diagonals are shortened so all eight sit on one circle.
  const double d = off * std::sqrt(0.5);
  switch (l.placement) {
    case Anchor::center: return {a.x() - w / 2, a.y() - h / 2};
    case Anchor::above: return {a.x() - w / 2, a.y() - off - h};
    case Anchor::below: return {a.x() - w / 2, a.y() + off};
    case Anchor::left: return {a.x() - off - w, a.y() - h / 2};
    case Anchor::right: return {a.x() + off, a.y() - h / 2};
    case Anchor::above_left: return {a.x() - d - w, a.y() - d - h};
    case Anchor::above_right: return {a.x() + d, a.y() - d - h};
    case Anchor::below_left: return {a.x() - d - w, a.y() + d};
    case Anchor::below_right: return {a.x() + d, a.y() + d};
  }
  return a;
}

LabelInk label_ink(const Label& l, const Vec2& origin) {
  LabelInk ink;
  const int ox = int(std::lround(origin.x())), oy = int(std::lround(origin.y()));
  const auto& b = l.bitmap;
  for (int y = 0; y < b.height; ++y) {
    for (int x = 0; x < b.width; ++x) {
      if (b.coverage[size_t(y) * size_t(b.width) + size_t(x)] < 128) continue;
      const int px = ox + x, py = oy + y;
      ink.pixels.push_back({px, py});
      ink.x0 = std::min(ink.x0, px); ink.y0 = std::min(ink.y0, py); ink.x1 = std::max(ink.x1, px); ink.y1 = std::max(ink.y1, py);
    }
  }
  return ink;
}

LabelInk label_region(const Label& l, const Vec2& origin) {
  const auto& b = l.bitmap;
  const int w = b.width, h = b.height;
  const auto inked = [&](int x, int y) { return b.coverage[size_t(y) * size_t(w) + size_t(x)] >= 128; };
  // The first and last inked pixel of each row and of each column.
  std::vector<int> row_lo(size_t(std::max(h, 0)), w), row_hi(size_t(std::max(h, 0)), -1);
  std::vector<int> col_lo(size_t(std::max(w, 0)), h), col_hi(size_t(std::max(w, 0)), -1);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      if (!inked(x, y)) continue;
      row_lo[size_t(y)] = std::min(row_lo[size_t(y)], x), row_hi[size_t(y)] = std::max(row_hi[size_t(y)], x);
      col_lo[size_t(x)] = std::min(col_lo[size_t(x)], y), col_hi[size_t(x)] = std::max(col_hi[size_t(x)], y);
    }
  }
  LabelInk region;
  const int ox = int(std::lround(origin.x())), oy = int(std::lround(origin.y()));
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const bool in = (x >= row_lo[size_t(y)] && x <= row_hi[size_t(y)]) || (y >= col_lo[size_t(x)] && y <= col_hi[size_t(x)]);
      if (!in) continue;
      const int px = ox + x, py = oy + y;
      region.pixels.push_back({px, py});
      region.x0 = std::min(region.x0, px), region.y0 = std::min(region.y0, py);
      region.x1 = std::max(region.x1, px), region.y1 = std::max(region.y1, py);
    }
  }
  return region;
}

Vec2 label_anchor_px(const Label& l, const ViewTransform& view) {
  return l.in_pixels ? Vec2(l.anchor.head<2>()) : Vec2(view.world_to_pixel(l.anchor).head<2>());
}

}  // namespace geofig::draw
