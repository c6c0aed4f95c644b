// Bases and frames (§ 2, § 3.4): their vectors drawn bound at the origin.
#include "scene/item_kind.h"

#include "scene/objects.h"

namespace geofig::scene {

namespace {

using namespace item_marks;

// A named basis or frame, or one written inline: `basis: [[1, 0], [0.3, 1]]`,
// `frame: {origin: o, basis: [...]}`.
Record named_or_inline(ItemContext& x, std::initializer_list<const char*> kinds) {
  if (x.spec.IsScalar()) return record_of(x.r, x.spec, kinds);
  return object_record(x.r, x.kind, x.spec);
}

void build_basis(ItemContext& x) {
  [[maybe_unused]] auto& [r, item, spec, kind, c, s, panel, figure, at] = x;
  const Record b = named_or_inline(x, {"basis", "dual basis", "frame"});
  const int dim = int(std::get<double>(*b.field("dimension")));
  const Vec3 o = b.kind == "frame" && !item["at"] ? vector_field(b, "origin") : at;
  if (!c.labels.empty() && int(c.labels.size()) != dim) r.fail(item["labels"], "give one label per basis vector");
  std::vector<Vec3> vs;
  for (int i = 0; i < dim; ++i) {
    vs.push_back(vector_field(b, "b" + std::to_string(i + 1)));
    std::optional<LabelSpec> l;
    if (!c.labels.empty()) l = c.labels[size_t(i)];
    panel.arrows.push_back(arrow(o, o + vs.back(), c, s, l));
    panel.arrows.back().label_anchor = arrow_label_anchor(r, c, o, o + vs.back());
  }
  if (item["span"] && r.boolean(item["span"])) {
    Common dc = c;
    dc.dashed = true;
    dc.width = 0.5f;
    if (dim == 2) {
      LineMark l = line({o + vs[0], o + vs[0] + vs[1], o + vs[1]}, dc, s);
      l.label.reset();
      panel.lines.push_back(l);
    } else {
      for (int i = 0; i < 3; ++i) {
        const Vec3& u = vs[size_t(i)];
        const Vec3& v = vs[size_t((i + 1) % 3)];
        const Vec3& w = vs[size_t((i + 2) % 3)];
        for (const Vec3& base : {Vec3(o + v), Vec3(o + w), Vec3(o + v + w)}) {
          LineMark l = line({base, base + u}, dc, s);
          l.label.reset();
          panel.lines.push_back(l);
        }
      }
    }
  }
}

void build_frame(ItemContext& x) {
  [[maybe_unused]] auto& [r, item, spec, kind, c, s, panel, figure, at] = x;
  const Record f = named_or_inline(x, {"frame"});
  const int dim = int(std::get<double>(*f.field("dimension")));
  // `motion: m`: the frame moved with a body, origin m(o) and vectors R b_i
  // (eq. 4.7); `scale`: its vectors drawn that many times as long.
  const Motion m = item["motion"] ? motion_of(r, item["motion"]) : Motion{Mat3::Identity(), Vec3::Zero()};
  const double scale = item["scale"] ? r.number(item["scale"]) : 1.0;
  if (!(scale > 0)) r.fail(item["scale"], "the scale of a frame is a positive number");
  const Vec3 o = m.R * vector_field(f, "origin") + m.o_prime;
  for (int i = 0; i < dim; ++i) {
    std::optional<LabelSpec> l;
    if (!c.labels.empty() && size_t(i) < c.labels.size()) l = c.labels[size_t(i)];
    const Vec3 b = m.R * vector_field(f, "b" + std::to_string(i + 1));
    panel.arrows.push_back(arrow(o, o + scale * b, c, s, l));
    panel.arrows.back().label_anchor = arrow_label_anchor(r, c, o, o + scale * b);
  }
  PointMark p;
  p.at = o;
  p.color = c.color;
  p.radius_pt = 2.2f;
  if (item["origin_label"]) p.label = r.label(item["origin_label"], Placement::below_left);
  panel.points.push_back(p);
}

}  // namespace

std::vector<ItemKind> basis_kinds() {
  return {
      {"basis", {"span", "labels", "label_at"}, build_basis},
      {"frame", {"origin_label", "motion", "scale", "labels", "label_at"}, build_frame},
  };
}

}  // namespace geofig::scene
