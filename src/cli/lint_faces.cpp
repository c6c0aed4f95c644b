#include "cli/lint_faces.h"

#include <algorithm>
#include <cmath>

namespace geofig::cli {

using draw::Vec2;
using draw::Vec3;

namespace {
// From p to the whole line through a and b (not only the segment).
double distance_to_line(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 d = b - a;
  if (d.norm() < 1e-12) return (p - a).norm();
  return std::abs(d.x() * (p - a).y() - d.y() * (p - a).x()) / d.norm();
}
}  // namespace

PanelFaces::PanelFaces(const draw::Panel& panel, const draw::ViewGeometry& seen, const std::function<std::string(int)>& item_of)
    : panel_(panel), seen_(seen), item_of_(item_of) {
  // The analytic surfaces as the view tessellated them (a plane's patch, a
  // box's faces, a disc), the meshes, and each closed polyline's region (a
  // parallelogram drawn by its sides), fanned from its first corner.
  for (const draw::Mesh& m : seen.surfaces) add(item_of_(m.object_id), m.positions, m.indices, m.color.a >= 1.0f);
  for (const draw::Mesh& m : panel.meshes) add(item_of_(m.object_id), m.positions, m.indices, m.color.a >= 1.0f);
  for (const draw::Polyline& l : panel.polylines) {
    if (!l.closed || l.points.size() < 3) continue;
    std::vector<uint32_t> fan;
    for (uint32_t i = 1; i + 1 < l.points.size(); ++i) fan.insert(fan.end(), {0, i, i + 1});
    add(item_of_(l.object_id), l.points, fan, false);
  }
}

void PanelFaces::add(const std::string& item, const std::vector<Vec3>& positions, const std::vector<uint32_t>& indices,
                     bool opaque) {
  std::vector<Triangle>& out = faces_[item];
  for (size_t i = 0; i + 2 < indices.size(); i += 3) {
    Triangle t;
    t.opaque = opaque;
    bool seen = true;
    for (int k = 0; k < 3; ++k) {
      const Vec3& p = positions[indices[i + size_t(k)]];
      const draw::Vec4 clip = seen_.view.world_to_clip * draw::Vec4(p.x(), p.y(), p.z(), 1.0);
      if (!(clip.w() > 1e-9)) seen = false;  // behind the eye: no place on screen
      const Vec3 s = seen_.view.clip_to_pixel(clip);
      t.world[k] = p, t.screen[k] = s.head<2>(), t.depth[k] = s.z();
    }
    if (seen) out.push_back(t);
  }
}

const std::vector<PanelFaces::Triangle>* PanelFaces::faces(int id) const {
  const auto it = faces_.find(item_of_(id));
  return it == faces_.end() || it->second.empty() ? nullptr : &it->second;
}

std::vector<const PanelFaces::Triangle*> PanelFaces::covering(const std::vector<Triangle>& faces, const Vec2& q) {
  std::vector<const Triangle*> out;
  for (const Triangle& t : faces) {
    const Vec2 &a = t.screen[0], &b = t.screen[1], &c = t.screen[2];
    const double area = (b - a).x() * (c - a).y() - (b - a).y() * (c - a).x();
    if (std::abs(area) < 1e-9) continue;  // seen edge-on: no area on screen
    const double u = ((b - q).x() * (c - q).y() - (b - q).y() * (c - q).x()) / area;
    const double v = ((c - q).x() * (a - q).y() - (c - q).y() * (a - q).x()) / area;
    if (u >= 0 && v >= 0 && u + v <= 1) out.push_back(&t);
  }
  return out;
}

double PanelFaces::depth_at(const Triangle& t, const Vec2& q) {
  const Vec2 &a = t.screen[0], &b = t.screen[1], &c = t.screen[2];
  const double area = (b - a).x() * (c - a).y() - (b - a).y() * (c - a).x();
  const double u = ((b - q).x() * (c - q).y() - (b - q).y() * (c - q).x()) / area;
  const double v = ((c - q).x() * (a - q).y() - (c - q).y() * (a - q).x()) / area;
  return u * t.depth[0] + v * t.depth[1] + (1 - u - v) * t.depth[2];
}

std::vector<const PanelFaces::Triangle*> PanelFaces::seen_at(const std::vector<const Triangle*>& faces,
                                                             const std::vector<const Triangle*>& others, const Vec2& q) const {
  double front = 1e300;  // the nearest opaque face there, of either item
  for (const auto* list : {&faces, &others}) {
    for (const Triangle* t : *list) {
      if (t->opaque) front = std::min(front, depth_at(*t, q));
    }
  }
  std::vector<const Triangle*> out;
  for (const Triangle* t : faces) {
    // Behind the front one: hidden (a face in its plane, as near, is seen with it).
    if (depth_at(*t, q) <= front + kSameDepthNdc) out.push_back(t);
  }
  return out;
}

Vec3 PanelFaces::normal(const Triangle& t) { return (t.world[1] - t.world[0]).cross(t.world[2] - t.world[0]).normalized(); }

double PanelFaces::px_per_unit(const Vec3& p) const { return seen_.view.pixels_per_unit_at(panel_.camera, p); }

bool PanelFaces::coplanar(const Triangle& s, const Triangle& t) const {
  const Vec3 n = normal(s);
  return std::all_of(std::begin(t.world), std::end(t.world),
                     [&](const Vec3& p) { return std::abs(n.dot(p - s.world[0])) * px_per_unit(p) <= kSamePlacePx; });
}

bool PanelFaces::only_share_an_edge(int a, int b, const Vec2& at, const Vec2& along, double half_width) const {
  const std::vector<Triangle>* fa = faces(a);
  const std::vector<Triangle>* fb = faces(b);
  if (!fa || !fb || along.norm() < 1e-9) return false;  // a stroke of no face: it hides its twin
  const Vec2 across = Vec2(-along.y(), along.x()).normalized() * (half_width + kFaceProbePx);
  const Triangle *one = nullptr, *other = nullptr;  // a face of each beside the edge
  bool wall_inside = false;  // two opaque solids' coplanar walls there, seen by nobody
  for (const Vec2& q : {Vec2(at + across), Vec2(at - across)}) {
    const auto ha = covering(*fa, q), hb = covering(*fb, q);
    const auto seen_a = seen_at(ha, hb, q), seen_b = seen_at(hb, ha, q);
    const auto seen = [](const std::vector<const Triangle*>& in, const Triangle* t) {
      return std::find(in.begin(), in.end(), t) != in.end();
    };
    for (const Triangle* s : ha) {
      for (const Triangle* t : hb) {
        if (!coplanar(*s, *t)) continue;
        // The wall two opaque solids share lies inside them: its edges are
        // where the solids meet, drawn alike by both. Seen (glass, or a patch
        // in front), one patch is drawn on the other.
        if (s->opaque && t->opaque && !seen(seen_a, s) && !seen(seen_b, t)) {
          wall_inside = true;
          continue;
        }
        return false;
      }
    }
    if (!seen_a.empty()) one = seen_a.front();
    if (!seen_b.empty()) other = seen_b.front();
  }
  if (wall_inside) return true;
  if (!one || !other) return false;  // one of them has no area beside the stroke
  // The faces meet in space where their planes do: that line lies under the
  // strokes when the edge is theirs, elsewhere when two edges only line up on screen.
  const Vec3 na = normal(*one), nb = normal(*other), line = na.cross(nb);
  if (line.norm() < 1e-9) return coplanar(*one, *other);  // side by side in one plane, or apart
  const double da = na.dot(one->world[0]), db = nb.dot(other->world[0]);
  const Vec3 on_both = (da * nb.cross(line) + db * line.cross(na)) / line.squaredNorm();
  const Vec2 s = seen_.view.world_to_pixel(on_both).head<2>(), e = seen_.view.world_to_pixel(on_both + line).head<2>();
  return distance_to_line(at, s, e) <= std::max(0.75, half_width) + kSamePlacePx;
}

}  // namespace geofig::cli
