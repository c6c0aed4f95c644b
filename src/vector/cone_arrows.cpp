#include "vector/cone_arrows.h"

#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>

#include "draw/look.h"
#include "draw/view_tessellation.h"
#include "render/mesh_lighting.h"

namespace geofig::vector {

using draw::Vec2;
using draw::Vec3;
using draw::Vec4;

namespace {

constexpr double kPi = std::numbers::pi;
// The sides are cut into lines 4 degrees apart (a chord error of 6e-4 of the
// radius: none at any zoom; the shader's highlight, linear between two
// lines, within about a level of 8 bits), the caps' rims too.
constexpr int kRimSteps = 90;
// On SVG a band of linear gradient spans lines while it gives every line's
// colour within this much of the shader's (half a level of 8 bits).
constexpr double kColorTolerance = 0.5 / 255;
// A band is drawn this many lines into the next one, which covers it: no
// seam of paper where two anti-aliased edges meet.
constexpr int kOverlapSteps = 1;
// A cap facing the eye grows this much (pixels) under the side that meets it,
// for the same reason.
constexpr double kCapOverlapPx = 0.35;

struct Frame {
  Vec3 axis, e1, e2;
  explicit Frame(const Vec3& a) : axis(a.normalized()) {
    const Vec3 t = std::abs(axis.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
    e1 = axis.cross(t).normalized();
    e2 = axis.cross(e1);
  }
  Vec3 radial(double phi) const { return std::cos(phi) * e1 + std::sin(phi) * e2; }
};

// What decides how a point of a body is seen: where the eye is, and its lights.
struct Eye {
  const draw::Camera& camera;
  const draw::ViewTransform& view;
  render::MeshLights lights;
  // The direction from p to the eye (along the view for an orthographic camera).
  Vec3 to_eye(const Vec3& p) const {
    return camera.projection == draw::Projection::orthographic ? Vec3((camera.eye - camera.target).normalized())
                                                               : Vec3((camera.eye - p).normalized());
  }
  Vec2 pixel(const Vec3& p) const { return view.world_to_pixel(p).head<2>(); }
};

// The side of a cylinder or a cone: the lines from the rim about a0 (radius
// ra, 0 for a cone's tip) to the rim about b0 (radius rb), about the axis
// from b0 to a0.
struct Side {
  Vec3 a0, b0;
  double ra, rb;
  Frame frame;
  Side(const Vec3& a, const Vec3& b, double r_a, double r_b) : a0(a), b0(b), ra(r_a), rb(r_b), frame(a - b) {}
  Vec3 a(double phi) const { return a0 + ra * frame.radial(phi); }
  Vec3 b(double phi) const { return b0 + rb * frame.radial(phi); }
  // The outward normal along the line at phi: the radial direction tilted
  // towards the narrow end by the slope, as the tessellated cone's normals.
  Vec3 normal(double phi) const {
    const double h = (a0 - b0).norm();
    return (frame.radial(phi) + ((rb - ra) / h) * frame.axis).normalized();
  }
  // Every point of the line at phi has the same tangent plane, so whether it
  // faces the eye is decided once per line.
  bool faces(const Eye& eye, double phi) const { return normal(phi).dot(eye.to_eye(b(phi))) > 0; }
};

// The stretches of angle (from, to, to > from) where the side faces the eye,
// their ends refined by bisection to where it turns away: its silhouette.
std::vector<std::pair<double, double>> facing_stretches(const Side& side, const Eye& eye) {
  constexpr int n = kRimSteps;
  std::vector<bool> f(n);
  int away = -1;
  for (int k = 0; k < n; ++k) {
    f[size_t(k)] = side.faces(eye, 2 * kPi * k / n);
    if (!f[size_t(k)] && away < 0) away = k;
  }
  if (away < 0) return {{0.0, 2 * kPi}};
  const auto turn = [&](double lo, double hi) {  // faces(lo) != faces(hi)
    const bool at_lo = side.faces(eye, lo);
    for (int i = 0; i < 40; ++i) {
      const double mid = 0.5 * (lo + hi);
      (side.faces(eye, mid) == at_lo ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
  };
  std::vector<std::pair<double, double>> out;
  double start = 0;
  bool in = false;
  for (int s = 1; s <= n; ++s) {  // around once, from a sample facing away
    const int k = (away + s) % n;
    const double phi0 = 2 * kPi * (away + s - 1) / n, phi1 = 2 * kPi * (away + s) / n;
    if (f[size_t(k)] && !in) start = turn(phi0, phi1), in = true;
    if (!f[size_t(k)] && in) out.push_back({start, turn(phi0, phi1)}), in = false;
  }
  return out;
}

// The side where it faces the eye: a strip of lines, the shader's colour at
// each end of each (the highlight moves along a line with the eye's direction).
void add_side(const Side& side, const Eye& eye, const draw::Rgba& color, std::vector<ShadedStrip>& out) {
  for (const auto& [from, to] : facing_stretches(side, eye)) {
    const size_t n = size_t(std::max(2.0, std::ceil((to - from) / (2 * kPi / kRimSteps))));
    ShadedStrip strip;
    for (size_t i = 0; i <= n; ++i) {
      const double phi = from + (to - from) * double(i) / double(n);
      const Vec3 a = side.a(phi), b = side.b(phi), normal = side.normal(phi);
      strip.a.push_back(eye.pixel(a));
      strip.b.push_back(eye.pixel(b));
      strip.a_color.push_back(render::lit_color(color, normal, eye.to_eye(a), eye.lights));
      strip.b_color.push_back(render::lit_color(color, normal, eye.to_eye(b), eye.lights));
    }
    out.push_back(std::move(strip));
  }
}

// A flat cap (the disc about `center` with outward normal `normal`) where it
// faces the eye, in one colour, grown a little under the side that meets it.
void add_cap(const Side& side, const Vec3& center, const Vec3& normal, double radius, const Eye& eye,
             const draw::Rgba& color, std::vector<ShadedStrip>& out) {
  const Vec3 to_eye = eye.to_eye(center);
  if (normal.dot(to_eye) <= 0) return;
  ShadedStrip cap;
  cap.flat = true;
  cap.a_color = {render::lit_color(color, normal, to_eye, eye.lights)};
  const Vec2 c = eye.pixel(center);
  for (int k = 0; k < kRimSteps; ++k) {
    const double phi = 2 * kPi * k / kRimSteps;
    Vec2 q = eye.pixel(center + radius * side.frame.radial(phi));
    const Vec2 out_dir = q - c;
    if (side.faces(eye, phi) && out_dir.norm() > 1e-9) q += out_dir.normalized() * kCapOverlapPx;
    cap.b.push_back(q);
  }
  out.push_back(std::move(cap));
}

double max_channel_difference(const draw::Rgba& x, const draw::Rgba& y) {
  return std::max({std::abs(x.r - y.r), std::abs(x.g - y.g), std::abs(x.b - y.b)});
}

draw::Rgba mix(const draw::Rgba& x, const draw::Rgba& y, double t) {
  const auto m = [&](float p, float q) { return float(p + t * (q - p)); };
  return {m(x.r, y.r), m(x.g, y.g), m(x.b, y.b), m(x.a, y.a)};
}

// The path of lines i to j of a strip: along the b ends, back along the a ends
// (a cone's tip once).
void strip_path(cairo_t* cr, const ShadedStrip& s, size_t i, size_t j) {
  cairo_new_path(cr);
  cairo_move_to(cr, s.b[i].x(), s.b[i].y());
  for (size_t k = i + 1; k <= j; ++k) cairo_line_to(cr, s.b[k].x(), s.b[k].y());
  for (size_t k = j + 1; k-- > i;) {
    if (k < j && (s.a[k] - s.a[k + 1]).norm() < 1e-9) continue;
    cairo_line_to(cr, s.a[k].x(), s.a[k].y());
  }
  cairo_close_path(cr);
}

void set_rgba(cairo_t* cr, const draw::Rgba& c) { cairo_set_source_rgba(cr, c.r, c.g, c.b, c.a); }

void fill_with(cairo_t* cr, cairo_pattern_t* pattern) {
  cairo_set_source(cr, pattern);
  cairo_fill(cr);
  cairo_pattern_destroy(pattern);
}

// The strip as one mesh gradient: a patch between each two lines, its
// corners' colours the lines' ends'.
void fill_mesh(cairo_t* cr, const ShadedStrip& s) {
  cairo_pattern_t* mesh = cairo_pattern_create_mesh();
  for (size_t k = 0; k + 1 < s.b.size(); ++k) {
    cairo_mesh_pattern_begin_patch(mesh);
    cairo_mesh_pattern_move_to(mesh, s.a[k].x(), s.a[k].y());
    cairo_mesh_pattern_line_to(mesh, s.b[k].x(), s.b[k].y());
    cairo_mesh_pattern_line_to(mesh, s.b[k + 1].x(), s.b[k + 1].y());
    cairo_mesh_pattern_line_to(mesh, s.a[k + 1].x(), s.a[k + 1].y());
    const draw::Rgba* corner[4] = {&s.a_color[k], &s.b_color[k], &s.b_color[k + 1], &s.a_color[k + 1]};
    for (unsigned c = 0; c < 4; ++c) {
      cairo_mesh_pattern_set_corner_color_rgba(mesh, c, corner[c]->r, corner[c]->g, corner[c]->b, corner[c]->a);
    }
    cairo_mesh_pattern_end_patch(mesh);
  }
  strip_path(cr, s, 0, s.b.size() - 1);
  fill_with(cr, mesh);
}

// The strip as bands of linear gradients across the lines, from the middle
// of one line to the middle of another, each as wide as gives every line
// between within the tolerance.
void fill_bands(cairo_t* cr, const ShadedStrip& s) {
  const size_t n = s.b.size() - 1;
  std::vector<Vec2> g;
  std::vector<draw::Rgba> c;
  for (size_t k = 0; k <= n; ++k) {
    g.push_back(0.5 * (s.a[k] + s.b[k]));
    c.push_back(mix(s.a_color[k], s.b_color[k], 0.5));
  }
  const auto one_gradient = [&](size_t i, size_t j) {
    const Vec2 d = g[j] - g[i];
    const double dd = d.squaredNorm();
    for (size_t k = i + 1; k < j; ++k) {
      const double t = dd < 1e-12 ? 0.5 : std::clamp((g[k] - g[i]).dot(d) / dd, 0.0, 1.0);
      if (max_channel_difference(mix(c[i], c[j], t), c[k]) > kColorTolerance) return false;
    }
    return true;
  };
  for (size_t i = 0; i < n;) {
    size_t j = i + 1;
    while (j < n && one_gradient(i, j + 1)) ++j;
    strip_path(cr, s, i, std::min(n, j + size_t(kOverlapSteps)));
    cairo_pattern_t* band = cairo_pattern_create_linear(g[i].x(), g[i].y(), g[j].x(), g[j].y());
    cairo_pattern_add_color_stop_rgba(band, 0, c[i].r, c[i].g, c[i].b, c[i].a);
    cairo_pattern_add_color_stop_rgba(band, 1, c[j].r, c[j].g, c[j].b, c[j].a);
    cairo_pattern_set_extend(band, CAIRO_EXTEND_PAD);
    fill_with(cr, band);
    i = j;
  }
}

// Whether every vertex of the mesh is in front of the eye.
bool in_front_of_eye(const draw::Mesh& m, const draw::ViewTransform& view) {
  return std::all_of(m.positions.begin(), m.positions.end(), [&](const Vec3& p) {
    return (view.world_to_clip * Vec4(p.x(), p.y(), p.z(), 1.0)).w() > 1e-9;
  });
}

bool shape_of(const draw::Arrow& a) { return a.head == draw::ArrowHead::cone && a.color.a >= 1; }

// The arrow's mesh rasterised on the CPU at pixel centres: per pixel of its
// box (and one around it) the nearest window depth it can have within that
// pixel (its planes at the pixel's corners, as a multisample anywhere in it
// could see them), +inf where it comes within a pixel of no centre.
struct ArrowDepth {
  int x0 = 0, y0 = 0, w = 0, h = 0;
  std::vector<double> z;
  double at(int x, int y) const {
    if (x < x0 || y < y0 || x >= x0 + w || y >= y0 + h) return std::numeric_limits<double>::infinity();
    return z[size_t(y - y0) * size_t(w) + size_t(x - x0)];
  }
};

ArrowDepth rasterise(const draw::Mesh& m, const draw::ViewTransform& view, const draw::Viewport& vp) {
  std::vector<Vec3> q;
  double bx0 = 1e300, by0 = 1e300, bx1 = -1e300, by1 = -1e300;
  for (const Vec3& p : m.positions) {
    q.push_back(view.clip_to_pixel(view.world_to_clip * Vec4(p.x(), p.y(), p.z(), 1.0)));
    bx0 = std::min(bx0, q.back().x()); by0 = std::min(by0, q.back().y());
    bx1 = std::max(bx1, q.back().x()); by1 = std::max(by1, q.back().y());
  }
  ArrowDepth d;
  d.x0 = std::max(vp.x, int(std::floor(bx0)) - 1);
  d.y0 = std::max(vp.y, int(std::floor(by0)) - 1);
  d.w = std::max(0, std::min(vp.x + vp.width, int(std::ceil(bx1)) + 2) - d.x0);
  d.h = std::max(0, std::min(vp.y + vp.height, int(std::ceil(by1)) + 2) - d.y0);
  d.z.assign(size_t(d.w) * size_t(d.h), std::numeric_limits<double>::infinity());
  for (size_t t = 0; t + 2 < m.indices.size(); t += 3) {
    const Vec3 &a = q[m.indices[t]], &b = q[m.indices[t + 1]], &c = q[m.indices[t + 2]];
    const double area = (b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x());
    if (std::abs(area) < 1e-12) continue;
    // The plane's window depth, affine in the pixel (a plane stays a plane after projection).
    const auto depth = [&](double x, double y) {
      const double wb = ((x - a.x()) * (c.y() - a.y()) - (y - a.y()) * (c.x() - a.x())) / area;
      const double wc = ((b.x() - a.x()) * (y - a.y()) - (b.y() - a.y()) * (x - a.x())) / area;
      return 0.5 * (a.z() + wb * (b.z() - a.z()) + wc * (c.z() - a.z())) + 0.5;
    };
    const int x0 = std::max(d.x0, int(std::floor(std::min({a.x(), b.x(), c.x()}))));
    const int x1 = std::min(d.x0 + d.w - 1, int(std::ceil(std::max({a.x(), b.x(), c.x()}))));
    const int y0 = std::max(d.y0, int(std::floor(std::min({a.y(), b.y(), c.y()}))));
    const int y1 = std::min(d.y0 + d.h - 1, int(std::ceil(std::max({a.y(), b.y(), c.y()}))));
    for (int y = y0; y <= y1; ++y) {
      // The row's centre line crosses the triangle between these x (a long
      // thin triangle of a shaft covers little of its box).
      const double py = y + 0.5;
      double lo = 1e300, hi = -1e300;
      for (const auto& [u, v] : {std::pair{&a, &b}, std::pair{&b, &c}, std::pair{&c, &a}}) {
        if ((u->y() - py) * (v->y() - py) > 0 || u->y() == v->y()) continue;
        const double x = u->x() + (py - u->y()) / (v->y() - u->y()) * (v->x() - u->x());
        lo = std::min(lo, x), hi = std::max(hi, x);
      }
      if (lo > hi) continue;
      const int row_x0 = std::max(x0, int(std::floor(lo - 0.5))), row_x1 = std::min(x1, int(std::ceil(hi - 0.5)));
      for (int x = row_x0; x <= row_x1; ++x) {
        const double px = x + 0.5;
        const double wb = ((px - a.x()) * (c.y() - a.y()) - (py - a.y()) * (c.x() - a.x())) / area;
        const double wc = ((b.x() - a.x()) * (py - a.y()) - (b.y() - a.y()) * (px - a.x())) / area;
        if (wb < 0 || wc < 0 || wb + wc > 1) continue;
        const double z = std::min({depth(x, y), depth(x + 1, y), depth(x, y + 1), depth(x + 1, y + 1)});
        double& slot = d.z[size_t(y - d.y0) * size_t(d.w) + size_t(x - d.x0)];
        slot = std::min(slot, z);
      }
    }
  }
  // An arrow is no convex body: where the shaft stands in front of the head's
  // base, a sample of a pixel can see the shaft while its centre sees the
  // base; and its edge covers pixels whose centres it misses. Each pixel
  // takes the nearest depth of its neighbours too.
  std::vector<double> near = d.z;
  for (int y = 0; y < d.h; ++y) {
    for (int x = 0; x < d.w; ++x) {
      double& z = near[size_t(y) * size_t(d.w) + size_t(x)];
      for (int j = -1; j <= 1; ++j) {
        for (int i = -1; i <= 1; ++i) z = std::min(z, d.at(d.x0 + x + i, d.y0 + y + j));
      }
    }
  }
  d.z = std::move(near);
  return d;
}

// Window depth as eye depth (shaders/common.glsl's eye_depth).
double eye_depth(double window, const render::PanelDepth& d) {
  const double z = 2.0 * window - 1.0;
  if (d.orthographic) return 0.5 * ((d.far - d.near) * z + (d.far + d.near));
  return 2.0 * d.near * d.far / (d.far + d.near - z * (d.far - d.near));
}

}  // namespace

bool cone_arrows_as_shapes(const draw::SeenFigure& figure) {
  const draw::DrawList& list = figure.list;
  if (list.vector_surfaces == draw::VectorSurfaces::images) return false;
  bool any = false;
  for (size_t i = 0; i < list.panels.size(); ++i) {
    const draw::Panel& panel = list.panels[i];
    size_t k = 0;
    for (const draw::Arrow& a : panel.arrows) {
      if (a.head != draw::ArrowHead::cone) continue;
      const draw::Mesh& m = figure.views[i].arrow_meshes.at(k++);
      if (!shape_of(a)) continue;
      if (!in_front_of_eye(m, figure.views[i].view)) return false;
      any = true;
    }
  }
  return any;
}

std::vector<std::vector<ConeArrowShape>> plan_cone_arrows(const draw::SeenFigure& figure) {
  const draw::DrawList& list = figure.list;
  std::vector<std::vector<ConeArrowShape>> out(list.panels.size());
  const double px_per_pt = figure.px_per_pt();
  for (size_t i = 0; i < list.panels.size(); ++i) {
    const draw::Panel& panel = list.panels[i];
    const draw::ViewGeometry& seen = figure.views[i];
    const Eye eye{panel.camera, seen.view, render::mesh_lights(panel.camera)};
    size_t k = 0;
    for (const draw::Arrow& a : panel.arrows) {
      if (a.head != draw::ArrowHead::cone) continue;
      const size_t mesh = k++;
      if (!shape_of(a)) continue;
      const auto parts = draw::cone_arrow_parts(a, panel.camera, seen.view, px_per_pt);
      if (!parts) continue;
      ConeArrowShape shape;
      shape.mesh = mesh;
      shape.depth = 0.5 * (seen.view.world_to_pixel(parts->from).z() + seen.view.world_to_pixel(parts->tip).z());
      const Vec3 dir = (parts->tip - parts->from).normalized();
      // The shaft ends at the head's base: its end inside the head is never seen.
      const Side shaft(parts->from, parts->base, parts->shaft_radius, parts->shaft_radius);
      const Side head(parts->tip, parts->base, 0.0, parts->head_radius);
      std::vector<ShadedStrip> head_shapes, shaft_shapes;
      add_cap(head, parts->base, -dir, parts->head_radius, eye, a.color, head_shapes);
      const bool seen_from_behind = !head_shapes.empty();  // the head's base faces the eye
      add_side(head, eye, a.color, head_shapes);
      add_side(shaft, eye, a.color, shaft_shapes);
      add_cap(shaft, parts->from, -dir, parts->shaft_radius, eye, a.color, shaft_shapes);
      // Seen from behind, the shaft stands in front of the head's base; else the head in front of the shaft.
      auto& first = seen_from_behind ? head_shapes : shaft_shapes;
      auto& second = seen_from_behind ? shaft_shapes : head_shapes;
      shape.parts = std::move(first);
      shape.parts.insert(shape.parts.end(), second.begin(), second.end());
      out[i].push_back(std::move(shape));
    }
    std::stable_sort(out[i].begin(), out[i].end(),
                     [](const ConeArrowShape& x, const ConeArrowShape& y) { return x.depth > y.depth; });
  }
  return out;
}

void clip_cone_arrows(std::vector<std::vector<ConeArrowShape>>& arrows, const draw::SeenFigure& figure,
                      const render::SurfaceLayers& layers) {
  for (size_t i = 0; i < arrows.size(); ++i) {
    if (arrows[i].empty()) continue;
    const render::PanelDepth& d = layers.panels.at(i);
    const draw::Viewport& vp = d.viewport;
    std::vector<ArrowDepth> depth;
    for (const ConeArrowShape& s : arrows[i]) depth.push_back(rasterise(figure.views[i].arrow_meshes.at(s.mesh), d.view, vp));
    for (size_t k = 0; k < arrows[i].size(); ++k) {
      const ArrowDepth& mine = depth[k];
      bool hidden_somewhere = false;
      std::vector<PixelSpan> spans;
      // Its box and two pixels around it for the anti-aliased edges, all of it but the hidden pixels.
      const int x0 = std::max(vp.x, mine.x0 - 2), x1 = std::min(vp.x + vp.width, mine.x0 + mine.w + 2);
      const int y0 = std::max(vp.y, mine.y0 - 2), y1 = std::min(vp.y + vp.height, mine.y0 + mine.h + 2);
      for (int y = y0; y < y1; ++y) {
        int start = -1;
        for (int x = x0; x <= x1; ++x) {
          bool shown = x < x1;
          if (shown) {
            double z = mine.at(x, y);
            if (std::isfinite(z)) {
              for (size_t j = k + 1; j < depth.size(); ++j) z = std::min(z, depth[j].at(x, y));
              const double opaque = d.opaque[size_t(y - vp.y) * size_t(vp.width) + size_t(x - vp.x)];
              shown = !(opaque < 1 && eye_depth(opaque, d) < eye_depth(z, d) * (1.0 - draw::look::kInkDepthBias));
              hidden_somewhere |= !shown;
            }
          }
          if (shown && start < 0) start = x;
          if (!shown && start >= 0) {
            add_pixel_span(spans, {y, start, x, 1});
            start = -1;
          }
        }
      }
      if (hidden_somewhere) arrows[i][k].clip = spans.empty() ? std::vector<PixelSpan>{{y0, x0, x0, 1}} : spans;
    }
  }
}

namespace {

// Whole pixels of a rectangle, each marked or not.
struct PixelMask {
  render::PixelRect r;
  std::vector<uint8_t> on;
  PixelMask(const render::PixelRect& rect, bool value)
      : r(rect), on(rect.empty() ? 0 : size_t(rect.x1 - rect.x0) * size_t(rect.y1 - rect.y0), value ? 1 : 0) {}
  bool inside(int x, int y) const { return x >= r.x0 && y >= r.y0 && x < r.x1 && y < r.y1; }
  uint8_t& at(int x, int y) { return on[size_t(y - r.y0) * size_t(r.x1 - r.x0) + size_t(x - r.x0)]; }
  bool get(int x, int y) const { return inside(x, y) && on[size_t(y - r.y0) * size_t(r.x1 - r.x0) + size_t(x - r.x0)]; }
  // The pixels of `spans` marked (none given: all of them, a clip's "empty: all").
  static PixelMask of_spans(const render::PixelRect& rect, const std::vector<PixelSpan>& spans) {
    PixelMask m(rect, spans.empty());
    for (const PixelSpan& s : spans) {
      for (int y = std::max(s.y, rect.y0); y < std::min(s.y + s.rows, rect.y1); ++y) {
        for (int x = std::max(s.x0, rect.x0); x < std::min(s.x1, rect.x1); ++x) m.at(x, y) = 1;
      }
    }
    return m;
  }
  // The marked pixels as spans, row by row.
  std::vector<PixelSpan> spans() const {
    std::vector<PixelSpan> out;
    for (int y = r.y0; y < r.y1; ++y) {
      int start = -1;
      for (int x = r.x0; x <= r.x1; ++x) {
        const bool o = x < r.x1 && get(x, y);
        if (o && start < 0) start = x;
        if (!o && start >= 0) {
          add_pixel_span(out, {y, start, x, 1});
          start = -1;
        }
      }
    }
    return out;
  }
};

}  // namespace

void cut_fills_at_cone_arrows(const std::vector<std::vector<ConeArrowShape>>& arrows,
                              std::vector<std::vector<FlatFill>>& fills, const draw::SeenFigure& figure,
                              const render::SurfaceLayers& layers) {
  for (size_t i = 0; i < fills.size() && i < arrows.size(); ++i) {
    if (arrows[i].empty() || fills[i].empty()) continue;
    const render::PanelDepth& d = layers.panels.at(i);
    const draw::Viewport& vp = d.viewport;
    std::vector<ArrowDepth> depth;
    for (const ConeArrowShape& s : arrows[i]) depth.push_back(rasterise(figure.views[i].arrow_meshes.at(s.mesh), d.view, vp));
    for (FlatFill& f : fills[i]) {
      if (f.clip.empty()) continue;  // hidden nowhere
      const render::PixelRect box = fill_pixels(f, vp);
      PixelMask shown = PixelMask::of_spans(box, f.clip);
      PixelMask beside(box, false);
      for (size_t k = 0; k < arrows[i].size(); ++k) {
        const ArrowDepth& a = depth[k];
        const render::PixelRect around =
            render::PixelRect{a.x0 - 1, a.y0 - 1, a.x0 + a.w + 1, a.y0 + a.h + 1}.clipped(vp).clipped(box);
        if (around.empty()) continue;
        const PixelMask arrow_shown = PixelMask::of_spans(around, arrows[i][k].clip);
        // The cut pixels within a pixel of the arrow's own, where it is seen:
        // the depth it was cut by is the arrow's there (the renderer's
        // samples reach a little past the pixel centres rasterised here).
        bool any = false;
        for (int y = around.y0; y < around.y1; ++y) {
          for (int x = around.x0; x < around.x1; ++x) {
            if (shown.get(x, y) || beside.get(x, y)) continue;
            bool near = false;
            for (int j = -1; j <= 1 && !near; ++j) {
              for (int q = -1; q <= 1 && !near; ++q) near = std::isfinite(a.at(x + q, y + j)) && arrow_shown.get(x + q, y + j);
            }
            if (near) beside.at(x, y) = 1, any = true;
          }
        }
        if (any) f.arrows.push_back(k);
      }
      if (f.arrows.empty()) continue;
      // And the pixels it is seen on beside those, where the arrow's rim
      // lies over them: there too the fill goes up to the arrow's outline
      // and not over its rim.
      PixelMask rim = beside;
      for (int y = box.y0; y < box.y1; ++y) {
        for (int x = box.x0; x < box.x1; ++x) {
          if (!shown.get(x, y)) continue;
          bool near = false;
          for (int j = -1; j <= 1 && !near; ++j) {
            for (int q = -1; q <= 1 && !near; ++q) near = beside.get(x + q, y + j);
          }
          if (near) rim.at(x, y) = 1, shown.at(x, y) = 0;
        }
      }
      f.beside_arrows = rim.spans();
      f.clip_off_arrows = shown.spans();
      if (f.clip_off_arrows.empty()) f.clip_off_arrows = {{box.y0, box.x0, box.x0, 1}};  // seen nowhere else
    }
  }
}

void clip_outside_cone_arrow(cairo_t* cr, const ConeArrowShape& arrow, const render::PixelRect& box) {
  // Each part's outline with the box around it, by the even-odd rule: the
  // box but the part; the clips of its parts intersect.
  for (const ShadedStrip& part : arrow.parts) {
    cairo_new_path(cr);
    cairo_rectangle(cr, box.x0, box.y0, box.x1 - box.x0, box.y1 - box.y0);
    cairo_new_sub_path(cr);
    for (const Vec2& p : part.a) cairo_line_to(cr, p.x(), p.y());
    for (auto p = part.b.rbegin(); p != part.b.rend(); ++p) cairo_line_to(cr, p->x(), p->y());
    cairo_close_path(cr);
    cairo_set_fill_rule(cr, CAIRO_FILL_RULE_EVEN_ODD);
    cairo_clip(cr);
  }
  cairo_set_fill_rule(cr, CAIRO_FILL_RULE_WINDING);
}

void draw_cone_arrows(cairo_t* cr, const std::vector<ConeArrowShape>& arrows) {
  const bool svg = cairo_surface_get_type(cairo_get_target(cr)) == CAIRO_SURFACE_TYPE_SVG;
  for (const ConeArrowShape& s : arrows) {
    cairo_save(cr);
    if (!s.clip.empty()) {
      cairo_new_path(cr);
      for (const PixelSpan& span : s.clip) cairo_rectangle(cr, span.x0, span.y, span.x1 - span.x0, span.rows);
      cairo_clip(cr);
    }
    for (const ShadedStrip& part : s.parts) {
      if (part.flat) {
        cairo_new_path(cr);
        for (const Vec2& p : part.b) cairo_line_to(cr, p.x(), p.y());
        cairo_close_path(cr);
        set_rgba(cr, part.a_color[0]);
        cairo_fill(cr);
      } else if (svg) {
        fill_bands(cr, part);
      } else {
        fill_mesh(cr, part);
      }
    }
    cairo_restore(cr);
  }
}

}  // namespace geofig::vector
