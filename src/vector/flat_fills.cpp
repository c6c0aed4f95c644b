#include "vector/flat_fills.h"

#include <algorithm>
#include <cmath>
#include <optional>

#include "draw/view_tessellation.h"

namespace geofig::vector {

using draw::Vec2;
using draw::Vec3;
using draw::Vec4;

namespace {

// A flat surface of one colour: unlit, translucent, its vertices on one plane.
bool one_coloured_flat(const draw::Mesh& m) {
  if (m.shading != draw::Shading::unlit || !(m.color.a > 0 && m.color.a < 1) || m.positions.size() < 3 || m.indices.empty()) {
    return false;
  }
  const Vec3& a = m.positions[0];
  Vec3 n = Vec3::Zero();
  double scale = 0;
  for (const Vec3& p : m.positions) scale = std::max(scale, (p - a).norm());
  for (size_t i = 0; i + 2 < m.indices.size() && n.norm() <= 1e-12 * scale * scale; i += 3) {
    n = (m.positions[m.indices[i + 1]] - m.positions[m.indices[i]]).cross(m.positions[m.indices[i + 2]] - m.positions[m.indices[i]]);
  }
  if (n.norm() <= 1e-12 * scale * scale) return false;
  n.normalize();
  for (const Vec3& p : m.positions) {
    if (std::abs(n.dot(p - a)) > 1e-9 * std::max(1.0, scale)) return false;
  }
  return true;
}

// The mesh on screen, each triangle counter-clockwise (y down), and its NDC
// depths; nullopt when any vertex is behind the near plane.
std::optional<FlatFill> on_screen(const draw::Mesh& m, const draw::ViewTransform& view) {
  FlatFill f;
  f.color = m.color;
  std::vector<Vec3> q;
  q.reserve(m.positions.size());
  double z = 0;
  for (const Vec3& p : m.positions) {
    const Vec4 c = view.world_to_clip * Vec4(p.x(), p.y(), p.z(), 1.0);
    if (c.w() <= 1e-9 || c.z() < -c.w()) return std::nullopt;
    q.push_back(view.clip_to_pixel(c));
    z += q.back().z();
  }
  f.depth = z / double(q.size());
  double widest = 0;
  for (size_t i = 0; i + 2 < m.indices.size(); i += 3) {
    std::array<Vec2, 3> t{q[m.indices[i]].head<2>(), q[m.indices[i + 1]].head<2>(), q[m.indices[i + 2]].head<2>()};
    const Vec2 u = t[1] - t[0], v = t[2] - t[0];
    const double area = u.x() * v.y() - u.y() * v.x();
    if (area < 0) std::swap(t[1], t[2]);
    if (std::abs(area) > widest) {
      widest = std::abs(area);
      f.plane = {q[m.indices[i]], q[m.indices[i + 1]], q[m.indices[i + 2]]};
    }
    f.triangles.push_back(t);
  }
  if (widest <= 1e-9) return std::nullopt;  // seen edge-on: nothing to fill
  return f;
}

struct Box {
  double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
  void add(const Vec2& p) { x0 = std::min(x0, p.x()); y0 = std::min(y0, p.y()); x1 = std::max(x1, p.x()); y1 = std::max(y1, p.y()); }
  bool overlaps(const Box& o, double margin) const {
    return x0 - margin < o.x1 && o.x0 - margin < x1 && y0 - margin < o.y1 && o.y0 - margin < y1;
  }
};

Box screen_box(const draw::Mesh& m, const draw::ViewTransform& view) {
  Box b;
  for (const Vec3& p : m.positions) {
    const Vec4 c = view.world_to_clip * Vec4(p.x(), p.y(), p.z(), 1.0);
    if (c.w() <= 1e-9) return Box{-1e300, -1e300, 1e300, 1e300};
    b.add(view.clip_to_pixel(c).head<2>());
  }
  return b;
}

Box fill_box(const FlatFill& f) {
  Box b;
  for (const auto& t : f.triangles) {
    for (const Vec2& p : t) b.add(p);
  }
  return b;
}

// The window depth of the fill's plane at a pixel: a plane stays a plane
// after projection, so its NDC depth is affine in the pixel's x and y.
struct PlaneDepth {
  double a = 0, b = 0, c = 0;
  explicit PlaneDepth(const std::array<Vec3, 3>& p) {
    const Vec2 u = (p[1] - p[0]).head<2>(), v = (p[2] - p[0]).head<2>();
    const double du = p[1].z() - p[0].z(), dv = p[2].z() - p[0].z(), det = u.x() * v.y() - u.y() * v.x();
    a = (du * v.y() - dv * u.y()) / det;
    b = (dv * u.x() - du * v.x()) / det;
    c = p[0].z() - a * p[0].x() - b * p[0].y();
  }
  double window_at(double x, double y) const { return 0.5 * (a * x + b * y + c) + 0.5; }
};

}  // namespace

render::PixelRect fill_pixels(const FlatFill& f, const draw::Viewport& vp) {
  const Box b = fill_box(f);
  return render::PixelRect{std::max(vp.x, int(std::floor(b.x0)) - 2), std::max(vp.y, int(std::floor(b.y0)) - 2),
                           std::min(vp.x + vp.width, int(std::ceil(b.x1)) + 2),
                           std::min(vp.y + vp.height, int(std::ceil(b.y1)) + 2)};
}

std::vector<std::vector<FlatFill>> plan_flat_fills(const draw::SeenFigure& figure) {
  const draw::DrawList& list = figure.list;
  std::vector<std::vector<FlatFill>> out(list.panels.size());
  if (list.vector_surfaces == draw::VectorSurfaces::images) return out;
  for (size_t i = 0; i < list.panels.size(); ++i) {
    const draw::Panel& panel = list.panels[i];
    if (panel.viewport.width <= 0 || panel.viewport.height <= 0) continue;
    const draw::ViewGeometry& seen = figure.views[i];
    struct Candidate {
      const draw::Mesh* mesh;
      bool surface;
      size_t index;
    };
    std::vector<Candidate> all;
    for (size_t k = 0; k < seen.surfaces.size(); ++k) all.push_back({&seen.surfaces[k], true, k});
    for (size_t k = 0; k < panel.meshes.size(); ++k) all.push_back({&panel.meshes[k], false, k});
    for (const draw::Mesh& m : seen.arrow_meshes) all.push_back({&m, false, SIZE_MAX});
    for (const Candidate& c : all) {
      if (c.index == SIZE_MAX || !one_coloured_flat(*c.mesh)) continue;
      auto fill = on_screen(*c.mesh, seen.view);
      if (!fill) continue;
      if (list.vector_surfaces == draw::VectorSurfaces::automatic) {
        // Alone among the translucent surfaces on screen (with the PNG's two
        // pixels for anti-aliasing): then it is one layer wherever it is seen.
        const Box mine = screen_box(*c.mesh, seen.view);
        bool alone = true;
        for (const Candidate& o : all) {
          if (o.mesh == c.mesh || o.mesh->indices.empty() || o.mesh->color.a >= 1) continue;
          alone &= !mine.overlaps(screen_box(*o.mesh, seen.view), 4);
        }
        if (!alone) continue;
      }
      fill->surface = c.surface;
      fill->index = c.index;
      fill->pass = list.vector_surfaces == draw::VectorSurfaces::fills ? kAfterLayers : 0;
      out[i].push_back(std::move(*fill));
    }
  }
  return out;
}

draw::SeenFigure without_fill_colours(const draw::SeenFigure& figure, const std::vector<std::vector<FlatFill>>& fills) {
  draw::SeenFigure out = figure;
  for (size_t i = 0; i < fills.size(); ++i) {
    draw::Panel& panel = out.list.panels[i];
    for (const FlatFill& f : fills[i]) {
      if (f.surface) {
        panel.surfaces[f.index].color.a = 0;
        out.views[i].surfaces[f.index].color.a = 0;  // the mesh the renderer draws
      } else {
        panel.meshes[f.index].color.a = 0;
      }
    }
  }
  return out;
}

void place_flat_fills(std::vector<std::vector<FlatFill>>& fills, const render::SurfaceLayers& layers) {
  for (size_t i = 0; i < fills.size(); ++i) {
    const render::PanelDepth& d = layers.panels.at(i);
    const draw::Viewport& vp = d.viewport;
    const auto depth_at = [&](const std::vector<float>& buffer, int x, int y) {
      return buffer[size_t(y - vp.y) * size_t(vp.width) + size_t(x - vp.x)];
    };
    // The depth the PNG's peel holds a translucent surface against: the
    // opaque one's, or a cone head's decided as a whole.
    const auto occluder_at = [&](int x, int y) {
      const float decided = d.decided.empty() ? 1.0f : depth_at(d.decided, x, y);
      return decided < 1.0f ? decided : depth_at(d.opaque, x, y);
    };
    for (FlatFill& f : fills[i]) {
      const PlaneDepth plane(f.plane);
      // An opaque surface in front of the fill hides it on whole pixels, as
      // the peel discards its fragments: the clip is every pixel of its box
      // but those.
      const render::PixelRect box = fill_pixels(f, vp);
      const int x0 = box.x0, x1 = box.x1, y0 = box.y0, y1 = box.y1;
      bool hidden_somewhere = false;
      std::vector<PixelSpan> spans;
      for (int y = y0; y < y1; ++y) {
        int start = -1;
        for (int x = x0; x <= x1; ++x) {
          const bool shown = x < x1 && !(d.has_opaque && occluder_at(x, y) <= plane.window_at(x + 0.5, y + 0.5));
          if (x < x1 && !shown) hidden_somewhere = true;
          if (shown && start < 0) start = x;
          if (!shown && start >= 0) {
            add_pixel_span(spans, {y, start, x, 1});
            start = -1;
          }
        }
      }
      if (hidden_somewhere) {
        f.clip = spans.empty() ? std::vector<PixelSpan>{{y0, x0, x0, 1}} : spans;  // wholly hidden: an empty clip
      }
      if (f.pass == kAfterLayers) continue;
      // Alone on screen: its colour goes in the layer its depth was peeled into.
      f.pass = kAfterLayers;
      for (const auto& t : f.triangles) {
        const Vec2 c = (t[0] + t[1] + t[2]) / 3;
        const int x = int(std::floor(c.x())), y = int(std::floor(c.y()));
        if (x < vp.x || y < vp.y || x >= vp.x + vp.width || y >= vp.y + vp.height) continue;
        const double z = plane.window_at(x + 0.5, y + 0.5);
        for (size_t k = 0; k < d.layer_depths.size(); ++k) {
          if (std::abs(depth_at(d.layer_depths[k], x, y) - z) < 1e-5) {
            f.pass = int(k);
            break;
          }
        }
        if (f.pass != kAfterLayers) break;
      }
    }
  }
}

}  // namespace geofig::vector
