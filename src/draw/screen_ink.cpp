#include "draw/screen_ink.h"

#include <algorithm>
#include <cmath>

#include "draw/look.h"
#include "draw/opaque_depth.h"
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
  // What the opaque surfaces hide, and how each item draws what they hide:
  // ink a reader does not see is not ink here.
  const OpaqueDepth depth(panel, seen);
  const auto hidden = [&](const ScreenPoint& p, HiddenStyle style) {
    return style != HiddenStyle::on_top && depth.hides(p.xy, p.z);
  };
  const std::vector<double> dash = look::hidden_dash_px(px_per_pt);
  for (const Polyline* l : art.strokes) {
    InkStroke s, faded;  // as drawn; its hidden parts in the faded style
    s.half_width = faded.half_width = 0.5 * l->width_pt * px_per_pt;
    s.color = faded.color = l->color;
    faded.color.a *= look::kHiddenFade;
    s.object_id = faded.object_id = l->object_id;
    s.band = l->color.a < 0.5f && l->width_pt > 2.5f;
    faded.band = faded.color.a < 0.5f && l->width_pt > 2.5f;
    const size_t n = l->closed ? l->points.size() : l->points.size() - (l->points.empty() ? 0 : 1);
    double along = 0;  // the path's length on screen so far: the hidden dashes go on along it
    for (size_t i = 0; i < n; ++i) {
      ScreenPoint a, b;
      if (!project_segment(seen.view, l->points[i], l->points[(i + 1) % l->points.size()], a, b)) continue;
      if (!inside(a.xy) || !inside(b.xy)) cut(l->object_id);
      const double len = (b.xy - a.xy).norm();
      if (depth.empty() || l->hidden == HiddenStyle::on_top) {
        s.add(a.xy, b.xy);
        along += len;
        continue;
      }
      // Decided every half pixel along the centre line, as the vector back end
      // samples it; the pieces that go alike are joined into one segment (the
      // same ink, and placement and lint measure distances to each segment).
      const int steps = std::max(1, int(std::ceil(2 * len)));
      InkStroke* run = nullptr;  // where the current run of pieces goes
      double run_t0 = 0;
      const auto flush = [&](double t_end) {
        if (run) run->add(a.xy + (b.xy - a.xy) * run_t0, a.xy + (b.xy - a.xy) * t_end);
      };
      for (int k = 0; k < steps; ++k) {
        const double t0 = double(k) / steps, t1 = double(k + 1) / steps, tm = 0.5 * (t0 + t1);
        const ScreenPoint m{a.xy + (b.xy - a.xy) * tm, a.z + (b.z - a.z) * tm};
        const double at = along + len * tm;
        along += len / steps;
        InkStroke* to = nullptr;  // hide: not drawn
        if (!hidden(m, l->hidden)) {
          to = &s;
        } else if (l->hidden == HiddenStyle::faded) {
          to = &faded;
        } else if (l->hidden == HiddenStyle::dashed && std::fmod(at, dash[0] + dash[1]) < dash[0]) {
          to = &s;
        }
        if (to != run || k == 0) {
          if (k > 0) flush(t0);
          run = to;
          run_t0 = t0;
        }
      }
      flush(1.0);
    }
    if (!s.segments.empty()) ink.strokes.push_back(std::move(s));
    if (!faded.segments.empty()) ink.strokes.push_back(std::move(faded));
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
    for (const Vec2& p : {shape->from.xy, shape->tip.xy}) {
      if (!inside(p)) cut(a->object_id);
    }
    // A cone arrow's own mesh is its ink; a flat one is decided by parts, as
    // it is drawn: the head as a whole at its centroid, the shaft at its middle.
    const bool flat = a->head == ArrowHead::flat;
    const auto gone = [&](const ScreenPoint& p) { return flat && a->hidden == HiddenStyle::hide && hidden(p, a->hidden); };
    const ScreenPoint shaft_middle{0.5 * (shape->from.xy + shape->shaft_end.xy), 0.5 * (shape->from.z + shape->shaft_end.z)};
    if (shape->has_shaft && !gone(shaft_middle)) s.add(shape->from.xy, shape->shaft_end.xy);
    if (!gone(shape->head_centroid)) {
      s.add(shape->tip.xy, shape->base_left);
      s.add(shape->base_left, shape->base_right);
      s.add(shape->base_right, shape->tip.xy);
    }
    if (!s.segments.empty()) ink.strokes.push_back(std::move(s));
  }
  for (const Point* p : art.points) {
    const Vec2 q = pixel_of(panel.camera, panel.viewport, p->position);
    if (!inside(q)) cut(p->object_id);
    if (p->hidden == HiddenStyle::hide && hidden({q, point_decision_depth(*p, panel.camera, seen.view, px_per_pt)}, p->hidden)) {
      continue;  // behind a surface, not drawn
    }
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
