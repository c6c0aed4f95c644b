#include "draw/camera_fit.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "draw/screen_ink.h"
#include "draw/view_tessellation.h"

namespace geofig::draw {

namespace {

void add_mesh(const Mesh& m, std::vector<ContentMark>& out) {
  for (const Vec3& p : m.positions) out.push_back({p});
}

void add_stroke(const Polyline& l, double px_per_pt, std::vector<ContentMark>& out) {
  const double h = 0.5 * l.width_pt * px_per_pt;
  for (const Vec3& p : l.points) out.push_back({p, h, h, h, h});
}

// One axis of the screen. A mark's pixel along it is S/2 + (q - a) / sigma,
// where q is the mark's world coordinate along the axis, a the eye's, and
// sigma its world units per pixel: the ortho view height over the panel's
// height, or the mark's depth over the focal length in pixels. Each mark with
// its extents e- (towards smaller pixels) and e+ bounds a from both sides:
//   q - (S/2 - m+ - e+) sigma  <=  a  <=  q + (S/2 - m- - e-) sigma.
struct AxisMark {
  double q, minus, plus;
};

struct Axis {
  std::vector<AxisMark> marks;
  double span, margin_minus, margin_plus;
  // The interval of a allowed at these sigmas (empty when lo > hi), and the
  // sigmas of the marks that bound it.
  struct Interval {
    double lo = -1e300, hi = 1e300, sigma_lo = 1, sigma_hi = 1;
    bool empty() const { return lo > hi; }
    // Where the pixels free on the two sides are equal: a gap of (hi - a) / sigma_hi
    // on one side and (a - lo) / sigma_lo on the other.
    double centre() const { return (hi * sigma_lo + lo * sigma_hi) / (sigma_lo + sigma_hi); }
  };
  template <class Sigma>
  Interval interval(const Sigma& sigma_of) const {
    Interval v;
    for (size_t i = 0; i < marks.size(); ++i) {
      const double s = sigma_of(i);
      const double lo = marks[i].q - (0.5 * span - margin_plus - marks[i].plus) * s;
      const double hi = marks[i].q + (0.5 * span - margin_minus - marks[i].minus) * s;
      if (lo > v.lo) v.lo = lo, v.sigma_lo = s;
      if (hi < v.hi) v.hi = hi, v.sigma_hi = s;
    }
    return v;
  }
  // Larger sigma shrinks the content, so the bounds only part as it grows,
  // as long as every mark's extents leave room on its side.
  bool monotone() const {
    return std::all_of(marks.begin(), marks.end(), [&](const AxisMark& m) {
      return 0.5 * span - margin_plus - m.plus > 0 && 0.5 * span - margin_minus - m.minus > 0;
    });
  }
};

}  // namespace

std::vector<ContentMark> panel_content(const Panel& panel, double px_per_pt) {
  std::vector<ContentMark> out;
  const ViewGeometry seen = tessellate_for_fit(panel, px_per_pt);
  for (const Mesh& m : seen.surfaces) add_mesh(m, out);
  for (const Mesh& m : panel.meshes) add_mesh(m, out);
  for (const Mesh& m : seen.arrow_meshes) add_mesh(m, out);
  for (const Polyline& l : panel.polylines) add_stroke(l, px_per_pt, out);
  for (const Polyline& l : seen.arcs) add_stroke(l, px_per_pt, out);
  for (const Arrow& a : panel.arrows) {
    if (a.head == ArrowHead::cone) continue;  // its mesh is in seen.arrow_meshes
    const double shaft = 0.5 * a.shaft_width_pt * px_per_pt, head = 0.5 * a.head_width_pt * px_per_pt;
    out.push_back({a.from, shaft, shaft, shaft, shaft});
    out.push_back({a.to, head, head, head, head});
  }
  for (const Point& p : panel.points) {
    const double r = p.radius_pt * px_per_pt;
    out.push_back({p.position, r, r, r, r});
  }
  for (const Label& l : panel.labels) {
    if (l.in_pixels) continue;
    // The bitmap's box round the anchor at its side; a pixel more for the rounding of its place.
    const Vec2 o = label_origin(l, Vec2::Zero(), px_per_pt);
    out.push_back({l.anchor, 1 - o.x(), o.x() + l.bitmap.width + 1, 1 - o.y(), o.y() + l.bitmap.height + 1});
  }
  std::erase_if(out, [](const ContentMark& m) { return !m.at.allFinite(); });
  return out;
}

bool fit_camera(Camera& camera, const Viewport& viewport, const std::vector<ContentMark>& marks,
                const FitMargins& margins) {
  if (marks.empty() || viewport.width <= 0 || viewport.height <= 0) return false;
  // The eye frame, as view_matrix's rows: right, up, and back (from the target to the eye).
  const Mat4 eye_frame = view_matrix(camera);
  const Vec3 right = eye_frame.block<1, 3>(0, 0).transpose();
  const Vec3 up = eye_frame.block<1, 3>(1, 0).transpose();
  const Vec3 back = eye_frame.block<1, 3>(2, 0).transpose();

  Axis x{{}, double(viewport.width), margins.left, margins.right};
  Axis y{{}, double(viewport.height), margins.bottom, margins.top};  // y up: minus is down
  std::vector<double> depth;  // along back: the eye is in front of a mark when its coordinate is larger
  Vec3 lo = Vec3::Constant(1e300), hi = Vec3::Constant(-1e300);
  for (const ContentMark& m : marks) {
    x.marks.push_back({m.at.dot(right), m.left, m.right});
    y.marks.push_back({m.at.dot(up), m.down, m.up});
    depth.push_back(m.at.dot(back));
    lo = lo.cwiseMin(m.at);
    hi = hi.cwiseMax(m.at);
  }
  const double extent = (hi - lo).norm();
  if (!(extent > 1e-9 * (1 + lo.cwiseAbs().maxCoeff() + hi.cwiseAbs().maxCoeff()))) return false;
  if (!x.monotone() || !y.monotone()) return false;
  const double nearest = *std::max_element(depth.begin(), depth.end());
  const double farthest = *std::min_element(depth.begin(), depth.end());

  // One unknown, lambda, sets every mark's sigma: ortho, sigma = lambda; perspective, lambda is
  // the eye's coordinate along back and sigma = (lambda - depth) / focal (eq. of the pinhole).
  const bool ortho = camera.projection == Projection::orthographic;
  const double focal = 0.5 * viewport.height / std::tan(camera.fov_y_deg * std::numbers::pi / 360.0);
  const auto sigma = [&](double lambda) {
    return [&, lambda](size_t i) { return ortho ? lambda : (lambda - depth[i]) / focal; };
  };
  const auto fits = [&](double lambda) { return !x.interval(sigma(lambda)).empty() && !y.interval(sigma(lambda)).empty(); };
  // Below: too close (or too small a view) to hold it; above: it fits.
  double below = ortho ? 0 : nearest + 1e-6 * extent;
  double above = ortho ? extent / viewport.height : nearest + extent;
  for (int i = 0; i < 200 && !fits(above); ++i) above = below + 2 * (above - below);
  if (!fits(above)) return false;
  for (int i = 0; i < 100; ++i) {
    const double mid = 0.5 * (below + above);
    (fits(mid) ? above : below) = mid;
  }
  const double a = x.interval(sigma(above)).centre(), b = y.interval(sigma(above)).centre();
  if (ortho) {
    // The eye anywhere in front of everything: the depth range is fitted to what is drawn.
    const double ahead = nearest + std::max(1.0, extent);
    camera.eye = a * right + b * up + ahead * back;
    camera.target = camera.eye - (ahead - 0.5 * (nearest + farthest)) * back;
    camera.ortho_height = above * viewport.height;
  } else {
    camera.eye = a * right + b * up + above * back;
    camera.target = camera.eye - (above - 0.5 * (nearest + farthest)) * back;
  }
  return true;
}

bool fit_panel_to_content(Panel& panel, double px_per_pt, double margin_px) {
  return fit_panels_to_content({&panel}, px_per_pt, margin_px);
}

bool fit_panels_to_content(const std::vector<Panel*>& steps, double px_per_pt, double margin_px) {
  if (steps.empty()) return false;
  Panel& first = *steps.front();
  FitMargins m{margin_px, margin_px, margin_px, margin_px};
  for (const Label& l : first.labels) {
    if (!l.in_pixels) continue;  // the tag: the content starts below it
    const Vec2 o = label_origin(l, label_anchor_px(l, ViewTransform{}), px_per_pt);
    m.top = std::max(m.top, o.y() - first.viewport.y + l.bitmap.height + 0.5 * margin_px);
  }
  std::vector<ContentMark> all;
  for (const Panel* p : steps) {
    const std::vector<ContentMark> marks = panel_content(*p, px_per_pt);
    all.insert(all.end(), marks.begin(), marks.end());
  }
  if (!fit_camera(first.camera, first.viewport, all, m)) return false;
  for (Panel* p : steps) p->camera = first.camera;
  return true;
}

}  // namespace geofig::draw
