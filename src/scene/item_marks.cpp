#include "scene/item_marks.h"

#include <algorithm>
#include <cmath>

namespace geofig::scene::item_marks {

Color with_alpha(Color c, double a) {
  c.a = float(a);
  return c;
}

std::vector<float> dash_of(const Common& c) {
  return c.dashed ? std::vector<float>{3.0f, 2.0f} : std::vector<float>{};
}

ArrowMark arrow(const Vec3& from, const Vec3& to, const Common& c, const StyleSpec& s, std::optional<LabelSpec> label) {
  ArrowMark a;
  a.from = from;
  a.to = to;
  a.color = c.color;
  a.cone = c.cone;
  a.width_pt = c.width.value_or(float(s.arrow_pt));
  a.dash = dash_of(c);
  a.hidden = c.hidden.value_or(HiddenStyle::dashed);
  a.label = std::move(label);
  return a;
}

LineMark line(std::vector<Vec3> pts, const Common& c, const StyleSpec& s) {
  LineMark l;
  l.points = std::move(pts);
  l.color = c.color;
  l.width_pt = c.width.value_or(float(s.stroke_pt));
  l.dash = dash_of(c);
  l.hidden = c.hidden.value_or(HiddenStyle::dashed);
  l.label = c.label;
  return l;
}

LineMark right_angle_mark(const Vec3& at, const Vec3& u, const Vec3& v, double size, const Common& c, const StyleSpec& s) {
  const Vec3 a = size * u.normalized(), b = size * v.normalized();
  Common rc = c;
  if (!c.width) rc.width = 0.6f;
  LineMark mark = line({at + a, at + a + b, at + b}, rc, s);
  // One mark, one look: a leg running into a shaft or through a plane does
  // not leave it half dashed.
  mark.whole = true;
  return mark;
}

namespace {
double length_of(const LineMark& l) {
  if (l.arc) return std::abs(l.arc->arc.angle) * l.arc->arc.radius;
  double sum = 0;
  for (size_t i = 1; i < l.points.size(); ++i) sum += (l.points[i] - l.points[i - 1]).norm();
  if (l.closed && l.points.size() > 2) sum += (l.points.front() - l.points.back()).norm();
  return sum;
}
}  // namespace

void add_heads(const Reader& r, const YAML::Node& item, std::vector<LineMark>& lines, size_t first) {
  const YAML::Node heads = item["heads"];
  if (!heads) return;
  if (!heads.IsSequence() || heads.size() == 0) r.fail(heads, "heads is a list of fractions of the line's length, [0.5] for one halfway");
  double total = 0;
  for (size_t i = first; i < lines.size(); ++i) total += length_of(lines[i]);
  for (const auto& h : heads) {
    const double f = r.number(h);
    if (!(f > 0 && f <= 1)) r.fail(h, "a head stands at a fraction of the line's length above 0 and at most 1 (the end)");
    if (lines.size() == first || !(total > 0)) r.fail(h, "the line has no length to put a head on");
    // The piece of a broken path the fraction falls in, and the fraction of that piece.
    double before = 0;
    for (size_t i = first; i < lines.size(); ++i) {
      const double len = length_of(lines[i]);
      if (f * total <= before + len || i + 1 == lines.size()) {
        const double local = len > 0 ? std::clamp((f * total - before) / len, 0.0, 1.0) : 1.0;
        if (f == 1 || local >= 1) lines[i].head = true;
        else if (local > 0) lines[i].heads.push_back(local);
        break;
      }
      before += len;
    }
  }
}

TextMark text_mark(const Vec3& at, LabelSpec label, Color color) {
  TextMark t;
  t.at = at;
  t.label = std::move(label);
  t.color = color;
  return t;
}

LabelSpec default_label(const std::string& tex, Placement p) {
  LabelSpec l;
  l.text = tex;
  l.placement = p;
  return l;
}

LabelAlong label_along(const Reader& r, const Common& c) {
  if (!c.label_at) return {};
  const YAML::Node& n = *c.label_at;
  if (n.IsScalar()) {
    const std::string w = n.Scalar();
    if (w == "start") return {Along::start};
    if (w == "middle") return {Along::middle};
    if (w == "end" || w == "tip") return {Along::end};
  }
  if (!n.IsScalar()) r.fail(n, "label_at is start, middle, end (or tip), or a number along the item");
  return {Along::number, r.number(n)};
}

double fraction_of(const Reader& r, const Common& c, const LabelAlong& along) {
  if (!(along.number >= 0 && along.number <= 1)) {
    r.fail(*c.label_at, "label_at is a fraction of the item's length, from 0 (its start) to 1 (its end)");
  }
  return along.number;
}

Vec3 point_along(const std::vector<Vec3>& pts, double fraction) {
  double total = 0;
  for (size_t i = 1; i < pts.size(); ++i) total += (pts[i] - pts[i - 1]).norm();
  double left = fraction * total;
  for (size_t i = 1; i < pts.size(); ++i) {
    const double piece = (pts[i] - pts[i - 1]).norm();
    if (left <= piece && piece > 0) return pts[i - 1] + (left / piece) * (pts[i] - pts[i - 1]);
    left -= piece;
  }
  return pts.back();
}

std::optional<Vec3> arrow_label_anchor(const Reader& r, const Common& c, const Vec3& from, const Vec3& to) {
  const LabelAlong along = label_along(r, c);
  switch (along.where) {
    case Along::unset:
    case Along::end: return std::nullopt;
    case Along::start: return from;
    case Along::middle: return Vec3(0.5 * (from + to));
    case Along::number: return Vec3(from + fraction_of(r, c, along) * (to - from));
  }
  return std::nullopt;
}

std::optional<Vec3> path_label_anchor(const Reader& r, const Common& c, const std::vector<Vec3>& pts) {
  const LabelAlong along = label_along(r, c);
  switch (along.where) {
    case Along::unset:
    case Along::middle: return std::nullopt;
    case Along::start: return pts.front();
    case Along::end: return pts.back();
    case Along::number: return point_along(pts, fraction_of(r, c, along));
  }
  return std::nullopt;
}

const Record& record_of(const Reader& r, const YAML::Node& n, std::initializer_list<const char*> kinds) {
  const Record& rec = r.object(n);
  for (const char* k : kinds) {
    if (rec.kind == k) return rec;
  }
  r.fail(n, "'" + r.word(n) + "' is " + rec.kind + ", which this item cannot draw");
}

std::vector<Vec3> vectors_of(const Reader& r, const YAML::Node& n, size_t count, const char* what) {
  if (!n.IsSequence() || n.size() != count) r.fail(n, std::string(what) + " takes " + std::to_string(count) + " vectors");
  std::vector<Vec3> v;
  for (const auto& e : n) v.push_back(r.vector(e));
  return v;
}

Motion motion_of(const Reader& r, const YAML::Node& n) {
  const Value v = r.value(n);
  if (const Motion* m = std::get_if<Motion>(&v)) return *m;
  if (const PlaneMotion* m = std::get_if<PlaneMotion>(&v)) return embedded(*m);  // drawn in z = 0
  r.fail(n, std::string("expected a motion, found ") + type_name(v));
}

void add_broken_path(const std::vector<Vec3>& pts, double jump, const Common& c, const StyleSpec& s, PanelSpec& panel) {
  if (pts.empty()) return;
  std::vector<Vec3> piece{pts.front()};
  auto flush = [&] {
    if (piece.size() >= 2) {
      LineMark l = line(piece, c, s);
      l.label.reset();
      panel.lines.push_back(l);
    }
  };
  for (size_t i = 1; i < pts.size(); ++i) {
    if ((pts[i] - pts[i - 1]).norm() > jump) {
      flush();
      piece.clear();
    }
    piece.push_back(pts[i]);
  }
  flush();
}

}  // namespace geofig::scene::item_marks
