#include "vector/ink_pieces.h"

#include <algorithm>
#include <cmath>
#include <optional>

#include "draw/chord_sag.h"
#include "draw/dash_switch.h"
#include "draw/look.h"
#include "draw/paint_order.h"
#include "draw/screen_shapes.h"
#include "draw/whole_mark.h"

namespace geofig::vector {

using draw::HiddenStyle;
using draw::Vec2;

namespace {

// How an item's primitives look where they are seen a given way.
struct ItemLook {
  HiddenStyle hidden;
  bool hidden_behind_translucent;
  draw::Rgba color;
  std::vector<double> dash_px;  // the item's own dashes
  int object_id = 0;
};

struct Styled {
  bool drawn = false;
  int pass = 0;
  draw::Rgba color;
  std::vector<double> dash_px;
};

// `layers`: the panel's translucent layers (an `on_top` item comes after them all).
Styled style_for(const ItemLook& look, const Sight& sight, int layers, bool stroke, double px_per_pt) {
  if (look.hidden == HiddenStyle::on_top) return {true, layers, look.color, look.dash_px};
  Styled s{true, sight.pass, look.color, look.dash_px};
  if (sight.seen == Seen::front) return s;
  const bool hidden_style = sight.seen == Seen::hidden || look.hidden_behind_translucent;
  if (!hidden_style) return s;
  switch (look.hidden) {
    case HiddenStyle::hide: s.drawn = false; break;
    case HiddenStyle::dashed:
      if (stroke) {
        s.dash_px = draw::look::dash_where_hidden(look.dash_px, px_per_pt);
        break;
      }
      [[fallthrough]];  // a point or a head has no dashes: faded
    case HiddenStyle::faded: s.color.a *= draw::look::kHiddenFade; break;
    case HiddenStyle::on_top: break;
  }
  return s;
}

// Whether ink seen so is drawn in its item's hidden style.
bool in_hidden_style(const ItemLook& look, const Sight& sight) {
  return look.hidden != HiddenStyle::on_top && sight.seen != Seen::front &&
         (sight.seen == Seen::hidden || look.hidden_behind_translucent);
}

// Whether a stroke seen so is drawn in the hidden dash (which replaces its own, draw/look.h).
bool dashed_as_hidden(const ItemLook& look, const Sight& sight) {
  return look.hidden == HiddenStyle::dashed && in_hidden_style(look, sight);
}

// Whether a run seen so has its dash pattern cleaned up where it switches
// (draw/dash_switch.h): the hidden dash, and a stroke's own dash where its
// hidden part is dashed or left out (a faded one goes on in the same pattern).
bool cleaned_at_switches(const ItemLook& look, const Sight& sight, const std::vector<double>& dash) {
  if (dash.empty()) return false;
  return dashed_as_hidden(look, sight) || look.hidden == HiddenStyle::hide ||
         (look.hidden == HiddenStyle::dashed && !in_hidden_style(look, sight));
}

// A stretch of a path seen one way, and whether the path switches to
// another way of being seen right before or after it (not a path's end,
// nor a break where it leaves the view).
struct PathRun {
  StrokeRun run;
  Sight sight;
  bool after_switch = false, before_switch = false;
};

double path_length(const std::vector<Vec2>& pts) {
  double length = 0;
  for (size_t i = 1; i < pts.size(); ++i) length += (pts[i] - pts[i - 1]).norm();
  return length;
}

// The part of a path between arc lengths `from` and `to` from its start.
std::vector<Vec2> sub_path(const std::vector<Vec2>& pts, double from, double to) {
  std::vector<Vec2> out;
  double at = 0;
  for (size_t i = 1; i < pts.size(); ++i) {
    const double len = (pts[i] - pts[i - 1]).norm(), next = at + len;
    if (next >= from && at <= to && len > 0) {
      if (out.empty()) out.push_back(pts[i - 1] + (pts[i] - pts[i - 1]) * (std::max(from, at) - at) / len);
      out.push_back(pts[i - 1] + (pts[i] - pts[i - 1]) * (std::min(to, next) - at) / len);
    }
    at = next;
  }
  return out;
}

// One primitive's pieces, with the key it is sorted by.
struct Primitive {
  double depth = 0;  // mean NDC depth: larger is farther
  draw::look::PaintGroup group = draw::look::PaintGroup::line_art;  // its place in the painter's order
  size_t item = 0;  // the line art it draws (draw::painted_over)
  std::vector<Piece> pieces;
};

class Builder {
 public:
  Builder(const draw::ViewTransform& view, const draw::Camera& camera, const DepthOracle& oracle, double px_per_pt)
      : view_(view), camera_(camera), oracle_(oracle), px_per_pt_(px_per_pt) {}

  // A path, cut into runs where what hides it changes, the runs joined across
  // its vertices while they are seen alike.
  void stroke(const std::vector<draw::Vec3>& pts, bool closed, double width_pt, const ItemLook& look,
              bool surface_outline = false) {
    if (pts.size() < 2) return;
    Primitive prim;
    if (surface_outline) prim.group = draw::look::PaintGroup::surface_outline;
    double z_sum = 0;
    int z_count = 0;
    double arc = 0;
    std::vector<PathRun> runs;
    bool open = false;  // the last run goes on: the next segment starts where it stopped
    const double width_px = width_pt * px_per_pt_;
    const size_t n = closed ? pts.size() : pts.size() - 1;
    const std::vector<double> sags = draw::chord_sags(pts, closed);  // as the PNG's ink builder
    for (size_t i = 0; i < n; ++i) {
      draw::ScreenPoint a, b;
      if (!draw::project_segment(view_, pts[i], pts[(i + 1) % pts.size()], a, b)) {
        open = false;
        continue;
      }
      z_sum += a.z + b.z;
      z_count += 2;
      const double len = (b.xy - a.xy).norm();
      for (const Run& r : runs_along(oracle_, a, b, sags[i])) {
        const Vec2 p0 = a.xy + (b.xy - a.xy) * r.t0, p1 = a.xy + (b.xy - a.xy) * r.t1;
        const bool switches = open && !(runs.back().sight == r.sight);
        if (!open || switches) {
          if (switches) runs.back().before_switch = true;
          runs.push_back({StrokeRun{{p0}, width_px, {}, arc + r.t0 * len, i == 0 && r.t0 == 0 && !closed, false}, r.sight,
                          switches});
          open = true;
        }
        runs.back().run.points.push_back(p1);
      }
      arc += len;
    }
    if (!runs.empty() && open) runs.back().run.round_end = !closed;
    merge_flicker(runs, look, width_px);
    add_runs(prim, runs, look);
    prim.depth = z_count ? z_sum / z_count : 0;
    add(std::move(prim), look.object_id);
  }

  // A mark drawn as a whole (draw/whole_mark.h), as the PNG's ink shader
  // draws it: in its hidden style all along when enough of its samples are
  // hidden (with `hidden_behind: all`, behind glass too); else in its own
  // style, its parts behind a surface left out, each part among the layers
  // where it is, as a stroke's.
  void whole_mark(const draw::WholeMarkPath& path, double width_pt, const ItemLook& look) {
    int behind_opaque = 0, behind_any = 0;
    for (const draw::ScreenPoint& s : path.samples()) {
      const Seen seen = oracle_.classify(s.xy, s.z).seen;
      behind_opaque += seen == Seen::hidden;
      behind_any += seen != Seen::front;
    }
    const bool hidden = draw::whole_mark_hidden(behind_opaque);
    const bool glass_hidden = !hidden && look.hidden_behind_translucent && draw::whole_mark_hidden(behind_any);
    // The style all along: a seen run keeps its place among the layers.
    const auto styled = [&](const Sight& s) {
      if (hidden) return Sight{Seen::hidden, -1};
      return Sight{glass_hidden ? Seen::behind_translucent : Seen::front, s.pass};
    };
    const double width_px = width_pt * px_per_pt_;
    Primitive prim;
    std::vector<PathRun> runs;
    bool open = false;
    double arc = 0, z_sum = 0;
    const std::vector<draw::ScreenPoint>& p = path.points;
    for (size_t i = 0; i + 1 < p.size(); ++i) {
      const draw::ScreenPoint &a = p[i], &b = p[i + 1];
      z_sum += a.z + b.z;
      const double len = (b.xy - a.xy).norm();
      const std::vector<Run> seg_runs = hidden ? std::vector<Run>{{0, 1, Sight{Seen::hidden, -1}}} : runs_along(oracle_, a, b);
      for (const Run& r : seg_runs) {
        if (r.sight.seen == Seen::hidden && !hidden) {  // covered by what is in front of it
          if (open) runs.back().run.round_end = false;
          open = false;
          continue;
        }
        const Sight sight = styled(r.sight);
        const Vec2 p0 = a.xy + (b.xy - a.xy) * r.t0, p1 = a.xy + (b.xy - a.xy) * r.t1;
        if (open && !(runs.back().sight == sight)) {  // into another layer's pass: a square cut
          runs.back().run.round_end = false;
          open = false;
        }
        if (!open) {
          const bool path_start = i == 0 && r.t0 == 0;
          runs.push_back({StrokeRun{{p0}, width_px, {}, arc + r.t0 * len, path_start, true}, sight});
          open = true;
        }
        runs.back().run.points.push_back(p1);
      }
      arc += len;
    }
    add_runs(prim, runs, look);
    prim.depth = z_sum / double(2 * (p.size() - 1));
    add(std::move(prim), look.object_id);
  }

  void arrow(const draw::Arrow& a) {
    const auto shape = draw::flat_arrow_shape(a, view_, px_per_pt_);
    if (!shape) return;
    const ItemLook look{a.hidden, a.hidden_behind_translucent, a.color, draw::look::dash_px(a.dash, px_per_pt_), a.object_id};
    Primitive prim;
    if (shape->has_shaft) {
      Builder shaft(view_, camera_, oracle_, px_per_pt_);
      shaft.stroke_screen(shape->from, shape->shaft_end, a.shaft_width_pt, look);
      for (auto& p : shaft.primitives_) prim.pieces.insert(prim.pieces.end(), p.pieces.begin(), p.pieces.end());
    }
    // The head is decided as a whole at its centroid, as the PNG decides it.
    const Vec2 lo = shape->tip.xy.cwiseMin(shape->base_left).cwiseMin(shape->base_right);
    const Vec2 hi = shape->tip.xy.cwiseMax(shape->base_left).cwiseMax(shape->base_right);
    add_area(prim, look, Triangle{shape->tip.xy, shape->base_left, shape->base_right}, lo, hi, shape->head_centroid.z,
             shape->head_centroid.xy);
    // The mean depth of the PNG's quads: the shaft's ends once, the head's tip twice as often.
    prim.depth = shape->has_shaft ? (shape->from.z + shape->shaft_end.z + 2 * shape->tip.z) / 4 : shape->tip.z;
    add(std::move(prim), a.object_id);
  }

  void point(const draw::Point& p) {
    const draw::Vec4 c = view_.world_to_clip * draw::Vec4(p.position.x(), p.position.y(), p.position.z(), 1.0);
    if (c.z() + c.w() < 0) return;
    const draw::Vec3 q = view_.clip_to_pixel(c);
    const ItemLook look{p.hidden, p.hidden_behind_translucent, p.color, {}, p.object_id};
    Primitive prim;
    prim.depth = q.z();
    const double r = p.radius_pt * px_per_pt_;
    add_area(prim, look, Disc{q.head<2>(), r, p.hollow ? (p.radius_pt - p.ring_pt) * px_per_pt_ : 0.0},
             q.head<2>() - Vec2(r, r), q.head<2>() + Vec2(r, r),
             draw::point_decision_depth(p, camera_, view_, px_per_pt_), q.head<2>());
    add(std::move(prim), p.object_id);
  }

  // The item of the panel's line art the next primitives draw, and what each
  // item is painted after (draw::painted_over).
  void set_item(size_t item) { item_ = item; }
  void set_painted_over(draw::PaintedOver over) { painted_over_ = std::move(over); }

  std::vector<Piece> sorted() {
    // The PNG's painter's order (draw/paint_order.h).
    std::vector<draw::look::PaintGroup> groups;
    std::vector<double> depths;
    std::vector<size_t> items;
    for (const Primitive& p : primitives_) {
      groups.push_back(p.group);
      depths.push_back(p.depth);
      items.push_back(p.item);
    }
    const std::vector<size_t> order = draw::paint_order(groups, depths, items, painted_over_);
    std::vector<Piece> out;
    for (int pass = -1; pass <= oracle_.layers(); ++pass) {
      for (const size_t i : order) {
        for (const Piece& piece : primitives_[i].pieces) {
          if (piece.pass == pass) out.push_back(piece);
        }
      }
    }
    return out;
  }

 private:
  // A segment already on screen (an arrow's shaft).
  void stroke_screen(const draw::ScreenPoint& a, const draw::ScreenPoint& b, double width_pt, const ItemLook& look) {
    Primitive prim;
    std::vector<PathRun> runs;
    const double len = (b.xy - a.xy).norm();
    for (const Run& r : runs_along(oracle_, a, b)) {
      const Vec2 p0 = a.xy + (b.xy - a.xy) * r.t0, p1 = a.xy + (b.xy - a.xy) * r.t1;
      if (!runs.empty()) runs.back().before_switch = true;
      runs.push_back({StrokeRun{{p0, p1}, width_pt * px_per_pt_, {}, r.t0 * len, r.t0 == 0, false}, r.sight, !runs.empty()});
    }
    add_runs(prim, runs, look);
    add(std::move(prim), look.object_id);
  }

  // A line lying along a glass body's silhouette (its own outline) is seen
  // in front of the body at one sample and behind its near face at the next:
  // runs a few pixels long, drawn alike but before and after the layer in
  // turn, chop it into a barcode over whatever lies between (a dot). A run
  // shorter than the line's width between two runs seen alike, drawn in the
  // same style as they are (only its place among the layers differs), is
  // taken as seen as they are: the line's width cannot show it. A change of
  // style (hidden, dashed) is never merged away.
  void merge_flicker(std::vector<PathRun>& runs, const ItemLook& look, double width_px) const {
    for (size_t k = 1; k + 1 < runs.size();) {
      PathRun& before = runs[k - 1];
      const PathRun& mid = runs[k];
      const PathRun& after = runs[k + 1];
      const bool between_alike = mid.after_switch && mid.before_switch && before.sight == after.sight &&
                                 in_hidden_style(look, mid.sight) == in_hidden_style(look, before.sight);
      if (!between_alike || path_length(mid.run.points) >= width_px) {
        ++k;
        continue;
      }
      before.run.points.insert(before.run.points.end(), mid.run.points.begin() + 1, mid.run.points.end());
      before.run.points.insert(before.run.points.end(), after.run.points.begin() + 1, after.run.points.end());
      before.before_switch = after.before_switch;
      before.run.round_end = after.run.round_end;
      runs.erase(runs.begin() + long(k), runs.begin() + long(k) + 2);
    }
  }

  // A path's runs as pieces, each in the look it is seen with; where the
  // hidden pattern meets a seen part, no sliver of dash or gap
  // (draw/dash_switch.h); between two hidden parts it runs on.
  void add_runs(Primitive& prim, std::vector<PathRun>& runs, const ItemLook& look) {
    for (size_t k = 0; k < runs.size(); ++k) {
      PathRun& r = runs[k];
      const Styled st = style_for(look, r.sight, oracle_.layers(), true, px_per_pt_);
      if (!st.drawn || r.run.points.size() < 2) continue;
      r.run.dash_px = st.dash_px;
      if (!cleaned_at_switches(look, r.sight, st.dash_px)) {
        prim.pieces.push_back({st.pass, st.color, std::move(r.run), {}});
        continue;
      }
      const bool hidden = in_hidden_style(look, r.sight);
      const bool at_start = r.after_switch && in_hidden_style(look, runs[k - 1].sight) != hidden;
      const bool at_end = r.before_switch && in_hidden_style(look, runs[k + 1].sight) != hidden;
      const double from = r.run.dash_offset_px, to = from + path_length(r.run.points);
      const draw::CleanDashedRun clean = draw::clean_dash_switches({from, to}, st.dash_px, at_start, at_end);
      if (!clean.dashed.empty()) {
        StrokeRun dashed = r.run;
        dashed.points = sub_path(r.run.points, clean.dashed.from - from, clean.dashed.to - from);
        dashed.dash_offset_px = clean.dashed.from;
        dashed.round_start = r.run.round_start && clean.dashed.from == from;
        dashed.round_end = r.run.round_end && clean.dashed.to == to;
        prim.pieces.push_back({st.pass, st.color, std::move(dashed), {}});
      }
      for (const draw::ArcSpan& span : clean.solid) {
        StrokeRun solid{sub_path(r.run.points, span.from - from, span.to - from), r.run.width_px, {}, span.from, false, false};
        prim.pieces.push_back({st.pass, st.color, std::move(solid), {}});
      }
    }
  }

  // A filled shape over the pixels lo..hi, all at depth z: one piece when
  // every pixel is seen alike, else one per way it is seen, each clipped to
  // its pixels; or, given `decided_at`, one piece as that pixel is seen.
  void add_area(Primitive& prim, const ItemLook& look, const std::variant<StrokeRun, Triangle, Disc>& shape, const Vec2& lo,
                const Vec2& hi, double z, std::optional<Vec2> decided_at = std::nullopt) {
    if (decided_at) {
      // Decided as a whole at one pixel, as the PNG decides a point (its
      // centre: draw/look.h), never cut in two tones by a tilted surface.
      const Vec2 pixel(std::floor(decided_at->x()) + 0.5, std::floor(decided_at->y()) + 0.5);
      const Styled st = style_for(look, oracle_.classify(pixel, z), oracle_.layers(), false, px_per_pt_);
      if (st.drawn) prim.pieces.push_back({st.pass, st.color, shape, {}});
      return;
    }
    const int x0 = int(std::floor(lo.x())) - 1, x1 = int(std::ceil(hi.x())) + 1;
    const int y0 = int(std::floor(lo.y())) - 1, y1 = int(std::ceil(hi.y())) + 1;
    std::vector<std::pair<Sight, std::vector<PixelSpan>>> spans;  // by way seen, in order of appearance
    const auto add_span = [&](const Sight& sight, PixelSpan span) {
      for (auto& [s, list] : spans) {
        if (!(s == sight)) continue;
        add_pixel_span(list, span);
        return;
      }
      spans.push_back({sight, {span}});
    };
    for (int y = y0; y < y1; ++y) {
      int start = x0;
      Sight current = oracle_.classify(Vec2(x0 + 0.5, y + 0.5), z);
      for (int x = x0 + 1; x < x1; ++x) {
        const Sight s = oracle_.classify(Vec2(x + 0.5, y + 0.5), z);
        if (s == current) continue;
        add_span(current, {y, start, x, 1});
        start = x;
        current = s;
      }
      add_span(current, {y, start, x1, 1});
    }
    for (auto& [sight, list] : spans) {
      const Styled st = style_for(look, sight, oracle_.layers(), false, px_per_pt_);
      if (!st.drawn) continue;
      prim.pieces.push_back({st.pass, st.color, shape, spans.size() > 1 ? std::move(list) : std::vector<PixelSpan>{}});
    }
  }

  // Each piece tagged with the item it is ink of (Piece::ink); a primitive
  // of no item is an item of its own.
  void add(Primitive p, int object_id) {
    if (p.pieces.empty()) return;
    p.item = item_;
    const int ink = object_id != 0 ? object_id : --anonymous_;
    for (Piece& piece : p.pieces) piece.ink = ink;
    primitives_.push_back(std::move(p));
  }

  const draw::ViewTransform& view_;
  const draw::Camera& camera_;
  size_t item_ = 0;
  draw::PaintedOver painted_over_;
  const DepthOracle& oracle_;
  double px_per_pt_;
  std::vector<Primitive> primitives_;
  int anonymous_ = 0;
};

}  // namespace

void add_pixel_span(std::vector<PixelSpan>& spans, const PixelSpan& row) {
  for (auto it = spans.rbegin(); it != spans.rend() && it->y + it->rows >= row.y; ++it) {
    if (it->y + it->rows == row.y && it->x0 == row.x0 && it->x1 == row.x1) {
      ++it->rows;
      return;
    }
  }
  spans.push_back(row);
}

std::vector<Piece> ink_pieces(const draw::Panel& panel, const draw::ViewGeometry& seen, const DepthOracle& oracle,
                              double px_per_pt) {
  Builder b(seen.view, panel.camera, oracle, px_per_pt);
  const draw::LineArt art = draw::line_art(panel, seen);
  b.set_painted_over(draw::painted_over(art, panel.camera, seen.view, px_per_pt));
  draw::for_each_item(
      art,
      [&](size_t item, const draw::Polyline& l) {
        b.set_item(item);
        const ItemLook look{l.hidden, l.hidden_behind_translucent, l.color, draw::look::dash_px(l.dash, px_per_pt),
                            l.object_id};
        const auto whole = draw::whole_mark_path(l, seen.view);
        if (whole && l.hidden != HiddenStyle::on_top) b.whole_mark(*whole, l.width_pt, look);
        else b.stroke(l.points, l.closed, l.width_pt, look, l.surface_outline);
      },
      [&](size_t item, const draw::Arrow& a) { b.set_item(item), b.arrow(a); },
      [&](size_t item, const draw::Point& p) { b.set_item(item), b.point(p); });
  return b.sorted();
}

}  // namespace geofig::vector
