// Marks: vectors, arrows, points, segments, polylines, lines, right angles, arcs, labels,
// free vectors and rulers (§ 3.1-3.3).
#include "scene/item_kind.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

#include "base/limits.h"
#include "geometry/angle_axis.h"
#include "geometry/circle_arc.h"
#include "geometry/tolerance.h"

namespace geofig::scene {

namespace {

namespace g = geofig::geometry;
using namespace item_marks;

void build_vector(ItemContext& x) {
  [[maybe_unused]] auto& [r, item, spec, kind, c, s, panel, figure, at] = x;
  panel.arrows.push_back(arrow(at, at + r.vector(spec), c, s, c.label));
  panel.arrows.back().label_anchor = arrow_label_anchor(r, c, panel.arrows.back().from, panel.arrows.back().to);
}

void build_arrow(ItemContext& x) {
  [[maybe_unused]] auto& [r, item, spec, kind, c, s, panel, figure, at] = x;
  r.check_keys(spec, {"from", "to"}, "arrow");
  if (!spec["from"] || !spec["to"]) r.fail(spec, "an arrow needs from and to");
  panel.arrows.push_back(arrow(r.vector(spec["from"]), r.vector(spec["to"]), c, s, c.label));
  panel.arrows.back().label_anchor = arrow_label_anchor(r, c, panel.arrows.back().from, panel.arrows.back().to);
}

void build_point(ItemContext& x) {
  [[maybe_unused]] auto& [r, item, spec, kind, c, s, panel, figure, at] = x;
  PointMark p;
  p.at = r.vector(spec);
  p.color = c.color;
  p.hollow = c.hollow;
  p.radius_pt = c.radius_pt.value_or(2.2f);
  p.hidden = c.hidden.value_or(HiddenStyle::faded);
  p.label = c.label;
  panel.points.push_back(p);
}

void build_segment(ItemContext& x) {
  [[maybe_unused]] auto& [r, item, spec, kind, c, s, panel, figure, at] = x;
  LineMark l = line(vectors_of(r, spec, 2, "segment"), c, s);
  l.label_anchor = path_label_anchor(r, c, l.points);
  panel.lines.push_back(l);
  add_heads(r, item, panel.lines, panel.lines.size() - 1);
}

void build_polyline(ItemContext& x) {
  [[maybe_unused]] auto& [r, item, spec, kind, c, s, panel, figure, at] = x;
  if (!spec.IsSequence() || spec.size() < 2) r.fail(spec, "a polyline takes at least two points");
  std::vector<Vec3> pts;
  for (const auto& p : spec) pts.push_back(r.vector(p));
  LineMark l = line(pts, c, s);
  if (item["closed"]) l.closed = r.boolean(item["closed"]);
  if (l.closed) pts.push_back(pts.front());  // its length goes round, back to the start
  l.label_anchor = path_label_anchor(r, c, pts);
  panel.lines.push_back(l);
  add_heads(r, item, panel.lines, panel.lines.size() - 1);
}

void build_line(ItemContext& x) {
  [[maybe_unused]] auto& [r, item, spec, kind, c, s, panel, figure, at] = x;
  r.check_keys(spec, {"through", "direction", "extent"}, "line");
  if (!spec["through"] || !spec["direction"]) r.fail(spec, "a line needs a point it passes through and a direction");
  const Vec3 p = r.vector(spec["through"]), d = r.vector(spec["direction"]);
  if (d.norm() < g::kZeroLength) r.fail(spec["direction"], "the direction is the zero vector");
  double t0 = -2, t1 = 2;
  if (spec["extent"]) {
    if (!spec["extent"].IsSequence() || spec["extent"].size() != 2) r.fail(spec["extent"], "extent is [from, to]");
    t0 = r.number(spec["extent"][0]);
    t1 = r.number(spec["extent"][1]);
  }
  LineMark l = line({p + t0 * d, p + t1 * d}, c, s);
  // A number is the line's own parameter: the label at p + t d.
  const LabelAlong along = label_along(r, c);
  if (along.where == Along::number) {
    l.label_anchor = p + along.number * d;
  } else {
    l.label_anchor = path_label_anchor(r, c, l.points);
  }
  panel.lines.push_back(l);
  add_heads(r, item, panel.lines, panel.lines.size() - 1);
}

void build_right_angle(ItemContext& x) {
  [[maybe_unused]] auto& [r, item, spec, kind, c, s, panel, figure, at] = x;
  r.check_keys(spec, {"between", "size"}, "right_angle");
  const auto uv = vectors_of(r, spec["between"] ? spec["between"] : spec, 2, "right_angle");
  const double size = spec["size"] ? r.number(spec["size"]) : 0.12;
  if (uv[0].norm() < g::kZeroLength || uv[1].norm() < g::kZeroLength) r.fail(spec, "a right angle needs two non-zero vectors");
  panel.lines.push_back(right_angle_mark(at, uv[0], uv[1], size, c, s));
}

void build_arc(ItemContext& x) {
  [[maybe_unused]] auto& [r, item, spec, kind, c, s, panel, figure, at] = x;
  r.check_keys(spec, {"center", "axis", "from", "angle", "radius"}, "arc");
  if (!spec["axis"] || !spec["from"] || !spec["angle"]) r.fail(spec, "an arc needs an axis, a from direction and an angle");
  const Vec3 center = spec["center"] ? r.vector(spec["center"]) : Vec3(Vec3::Zero());
  auto axis = g::unit_axis(r.vector(spec["axis"]));
  if (!axis) r.fail(spec["axis"], axis.error().message);
  Vec3 from = r.vector(spec["from"]);
  from -= from.dot(*axis) * *axis;
  if (from.norm() < g::kZeroLength) r.fail(spec["from"], "the arc's from direction is along its axis");
  const double radius = spec["radius"] ? r.number(spec["radius"]) : from.norm();
  const double angle = r.number(spec["angle"]);
  const auto arc = g::circle_arc(center, *axis, from, radius, angle);
  if (!arc) r.fail(spec, arc.error().message);
  LineMark l = line({}, c, s);
  l.arc = ArcPath{*arc, 64};
  l.head = !item["arrow"] || r.boolean(item["arrow"]);  // along the arc at its tip (draw/view_tessellation)
  l.label = c.label;
  // Along the arc: its ends, or a number, a fraction of its angle.
  const LabelAlong along = label_along(r, c);
  if (along.where == Along::start) l.label_anchor = g::point_on(*arc, 0);
  if (along.where == Along::end) l.label_anchor = g::point_on(*arc, arc->angle);
  if (along.where == Along::number) l.label_anchor = g::point_on(*arc, fraction_of(r, c, along) * arc->angle);
  panel.lines.push_back(l);
  add_heads(r, item, panel.lines, panel.lines.size() - 1);
}

void build_label(ItemContext& x) {
  [[maybe_unused]] auto& [r, item, spec, kind, c, s, panel, figure, at] = x;
  panel.texts.push_back(text_mark(at, r.label(spec, c.placement), c.color));
}

// A free vector (§ 3.3): the class of all its translates, drawn bound at several anchors.
void build_free_vector(ItemContext& x) {
  [[maybe_unused]] auto& [r, item, spec, kind, c, s, panel, figure, at] = x;
  const Vec3 v = r.vector(spec);
  if (!item["anchors"] || !item["anchors"].IsSequence() || item["anchors"].size() == 0) {
    r.fail(item, "a free vector needs its anchors, the points it is drawn from");
  }
  bool first = true;
  for (const auto& a : item["anchors"]) {
    const Vec3 p = r.vector(a);
    panel.arrows.push_back(arrow(p, p + v, c, s, first ? c.label : std::nullopt));
    panel.arrows.back().label_anchor = arrow_label_anchor(r, c, p, p + v);
    first = false;
  }
}

// A marked ruler (§ 3.1, Fig. 3.1): a bar from its origin to its mark, the mark an arrow.
void build_ruler(ItemContext& x) {
  [[maybe_unused]] auto& [r, item, spec, kind, c, s, panel, figure, at] = x;
  r.check_keys(spec, {"from", "to"}, "ruler");
  if (!spec["from"] || !spec["to"]) r.fail(spec, "a ruler needs from and to (its origin and its mark)");
  const Vec3 a = r.vector(spec["from"]), b = r.vector(spec["to"]);
  Common bar = c;
  bar.color = c.has_color ? with_alpha(c.color, 0.35) : Color{0.55f, 0.45f, 0.3f, 0.35f};
  bar.width = c.width.value_or(7.0f);
  LineMark band = line({a, b}, bar, s);
  band.label.reset();
  panel.lines.push_back(band);
  Common mark = c;
  mark.width = 1.0f;
  panel.arrows.push_back(arrow(a, b, mark, s, c.label));
  panel.arrows.back().label_anchor = arrow_label_anchor(r, c, a, b);
}

// A parametric curve (a helix, a path of rotations in a diagram): its point
// expression evaluated along `over: {t: [a, b]}`, at `samples` even steps, or
// adaptively: 64 steps, each split while its middle point strays from the
// chord by more than 1/500 of the curve's size, so it is smooth where it bends.
void build_curve(ItemContext& x) {
  [[maybe_unused]] auto& [r, item, spec, kind, c, s, panel, figure, at] = x;
  r.check_keys(spec, {"point", "over", "samples"}, "curve");
  if (!spec["point"] || !spec["over"]) r.fail(spec, "a curve needs its point expression and over: {t: [from, to]}");
  const YAML::Node over = spec["over"];
  if (!over.IsMap() || over.size() != 1) r.fail(over, "over names one variable and its interval: {t: [0, 2*pi]}");
  const std::string var = over.begin()->first.Scalar();
  const YAML::Node interval = over.begin()->second;
  if (!interval.IsSequence() || interval.size() != 2) r.fail(interval, "the interval is [from, to]");
  Environment& env = r.env();
  if (env.params.count(var) || env.objects.count(var)) {
    r.fail(over.begin()->first, "'" + var + "' is already a parameter or an object of the scene; name the curve's variable otherwise");
  }
  const double t0 = r.number(interval[0]), t1 = r.number(interval[1]);
  if (!(t1 != t0)) r.fail(interval, "the interval is empty");
  auto point = [&](double t) {  // through x: clang 14's lambdas cannot capture structured bindings
    env.params[var] = t;
    return x.r.vector(x.spec["point"]);
  };
  std::vector<double> ts;
  std::vector<Vec3> pts;
  const int even = spec["samples"] ? r.whole(spec["samples"], 2, base::kMaxCurveSamples, "samples") : 64;
  for (int i = 0; i <= even; ++i) {
    ts.push_back(t0 + (t1 - t0) * i / even);
    pts.push_back(point(ts.back()));
  }
  if (!spec["samples"]) {
    Eigen::AlignedBox3d box;
    for (const Vec3& p : pts) box.extend(p);
    const double tolerance = 2e-3 * std::max(box.diagonal().norm(), 1e-12);
    for (int pass = 0; pass < 8; ++pass) {
      std::vector<double> t2{ts[0]};
      std::vector<Vec3> p2{pts[0]};
      bool split = false;
      for (size_t i = 1; i < ts.size(); ++i) {
        const double tm = 0.5 * (ts[i - 1] + ts[i]);
        const Vec3 m = point(tm);
        if ((m - 0.5 * (pts[i - 1] + pts[i])).norm() > tolerance && p2.size() + (ts.size() - i) + 2 <= size_t(base::kMaxCurveSamples)) {
          t2.push_back(tm);
          p2.push_back(m);
          split = true;
        }
        t2.push_back(ts[i]);
        p2.push_back(pts[i]);
      }
      ts.swap(t2);
      pts.swap(p2);
      if (!split) break;
    }
  }
  // The label's place: a number is a value of the curve's variable, the label
  // at its point; unset, the middle sample, as a line's.
  const LabelAlong along = label_along(r, c);
  if (along.where == Along::number && !(std::min(t0, t1) <= along.number && along.number <= std::max(t0, t1))) {
    r.fail(*c.label_at, "label_at is a value of the curve's variable " + var + ", within its interval");
  }
  std::optional<Vec3> anchor = along.where == Along::number ? std::optional<Vec3>(point(along.number))
                                                             : path_label_anchor(r, c, pts);
  env.params.erase(var);
  const size_t first = panel.lines.size();
  if (item["jump"]) {
    // A path of rotations through an identified boundary (the ball's antipodes): no chord across the
    // diagram; its label, which no one piece carries, stands on its own at the same place.
    add_broken_path(pts, r.number(item["jump"]), c, s, panel);
    if (c.label) panel.texts.push_back(text_mark(anchor.value_or(pts[pts.size() / 2]), *c.label, c.color));
  } else {
    panel.lines.push_back(line(std::move(pts), c, s));
    panel.lines.back().label_anchor = anchor;
  }
  // The head along the curve's end on screen (draw/view_tessellation), on its last piece.
  if (item["arrow"] && r.boolean(item["arrow"]) && !panel.lines.empty()) panel.lines.back().head = true;
  add_heads(r, item, panel.lines, first);
}

}  // namespace

std::vector<ItemKind> mark_kinds() {
  return {
      {"vector", {"at", "label", "label_at"}, build_vector},
      {"arrow", {"label", "label_at"}, build_arrow},
      {"point", {"label", "hollow", "radius"}, build_point},
      {"segment", {"heads", "label", "label_at"}, build_segment},
      {"polyline", {"closed", "heads", "label", "label_at"}, build_polyline},
      {"line", {"heads", "label", "label_at"}, build_line},
      {"right_angle", {"size", "label"}, build_right_angle},
      {"arc", {"arrow", "heads", "label", "label_at"}, build_arc},
      {"label", {}, build_label},
      {"free_vector", {"anchors", "label", "label_at"}, build_free_vector},
      {"ruler", {"label", "label_at"}, build_ruler},
      {"curve", {"arrow", "jump", "heads", "label", "label_at"}, build_curve},
  };
}

}  // namespace geofig::scene
