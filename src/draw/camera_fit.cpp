#include "draw/camera_fit.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>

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
    out.push_back({l.anchor, 1 - o.x(), o.x() + l.bitmap.width + 1, 1 - o.y(), o.y() + l.bitmap.height + 1, &l});
  }
  std::erase_if(out, [](const ContentMark& m) { return !m.at.allFinite(); });
  return out;
}

namespace {

// The marks of a panel seen along the camera's axes, and the one unknown,
// lambda, that sets every mark's sigma: ortho, sigma = lambda; perspective,
// lambda is the eye's coordinate along back and sigma = (lambda - depth) /
// focal (the pinhole's projection).
class Framing {
  bool ortho() const { return camera_.projection == Projection::orthographic; }
  double middle() const { return 0.5 * (nearest_ + farthest_); }
  auto sigma(double lambda) const {
    return [this, lambda](size_t i) { return ortho() ? lambda : (lambda - depth_[i]) / focal_; };
  }
  double gap(double lambda) const {
    const Axis::Interval u = x_.interval(sigma(lambda)), v = y_.interval(sigma(lambda));
    return std::max(u.lo - u.hi, v.lo - v.hi);
  }


 public:
  Framing(const Camera& camera, const Viewport& viewport, const std::vector<ContentMark>& marks, const FitMargins& margins)
      : camera_(camera), x_{{}, double(viewport.width), margins.left, margins.right},
        y_{{}, double(viewport.height), margins.bottom, margins.top} {  // y up: minus is down
    // The eye frame, as view_matrix's rows: right, up, and back (from the target to the eye).
    const Mat4 eye_frame = view_matrix(camera);
    right_ = eye_frame.block<1, 3>(0, 0).transpose();
    up_ = eye_frame.block<1, 3>(1, 0).transpose();
    back_ = eye_frame.block<1, 3>(2, 0).transpose();
    Vec3 lo = Vec3::Constant(1e300), hi = Vec3::Constant(-1e300);
    for (const ContentMark& m : marks) {
      x_.marks.push_back({m.at.dot(right_), m.left, m.right});
      y_.marks.push_back({m.at.dot(up_), m.down, m.up});
      depth_.push_back(m.at.dot(back_));  // the eye is in front of a mark when its coordinate is larger
      lo = lo.cwiseMin(m.at);
      hi = hi.cwiseMax(m.at);
    }
    extent_ = marks.empty() ? 0 : (hi - lo).norm();
    valid_ = !marks.empty() && viewport.width > 0 && viewport.height > 0 &&
             extent_ > 1e-9 * (1 + lo.cwiseAbs().maxCoeff() + hi.cwiseAbs().maxCoeff());
    if (!valid_) return;
    nearest_ = *std::max_element(depth_.begin(), depth_.end());
    farthest_ = *std::min_element(depth_.begin(), depth_.end());
    focal_ = 0.5 * viewport.height / std::tan(camera.fov_y_deg * std::numbers::pi / 360.0);
  }

  // The smallest lambda at which everything fits: the content as large as the
  // panel allows. Each bound on the eye's place is linear in lambda, so the
  // gap (the most a lower bound exceeds an upper one) is convex and the
  // lambdas where it fits are one interval: walk out until it fits or the gap
  // stops shrinking, find the least gap in between, then its left end.
  std::optional<double> smallest() const {
    if (!valid_) return std::nullopt;
    double below = ortho() ? 0 : nearest_ + 1e-6 * extent_;
    double above = ortho() ? extent_ / y_.span : nearest_ + extent_;
    double bracket = above;
    for (int i = 0; i < 200 && !fits(above); ++i) {
      bracket = below + 2 * (above - below);
      if (gap(bracket) >= gap(above)) break;
      above = bracket;
    }
    if (!fits(above)) {
      double a = below, b = bracket;
      for (int i = 0; i < 200; ++i) {
        const double m1 = a + (b - a) / 3, m2 = b - (b - a) / 3;
        if (gap(m1) <= gap(m2)) {
          b = m2;
        } else {
          a = m1;
        }
      }
      above = 0.5 * (a + b);
      if (!fits(above)) return std::nullopt;
    }
    for (int i = 0; i < 100; ++i) {
      const double mid = 0.5 * (below + above);
      (fits(mid) ? above : below) = mid;
    }
    return above;
  }
  // World units per pixel at the target (between the nearest and the farthest mark).
  double scale_at(double lambda) const { return ortho() ? lambda : (lambda - middle()) / focal_; }
  double lambda_for(double scale) const { return ortho() ? scale : middle() + scale * focal_; }
  bool fits(double lambda) const {
    return valid_ && !x_.interval(sigma(lambda)).empty() && !y_.interval(sigma(lambda)).empty();
  }

  void apply(Camera& camera, double lambda) const {
    const double a = x_.interval(sigma(lambda)).centre(), b = y_.interval(sigma(lambda)).centre();
    if (ortho()) {
      // The eye anywhere in front of everything: the depth range is fitted to what is drawn.
      const double ahead = nearest_ + std::max(1.0, extent_);
      camera.eye = a * right_ + b * up_ + ahead * back_;
      camera.target = camera.eye - (ahead - middle()) * back_;
      camera.ortho_height = lambda * y_.span;
    } else {
      camera.eye = a * right_ + b * up_ + lambda * back_;
      camera.target = camera.eye - (lambda - middle()) * back_;
    }
  }

 private:
  const Camera& camera_;
  Axis x_, y_;
  Vec3 right_, up_, back_;
  std::vector<double> depth_;
  double extent_ = 0, nearest_ = 0, farthest_ = 0, focal_ = 1;
  bool valid_ = false;
};

}  // namespace

std::optional<double> fit_scale(const Camera& camera, const Viewport& viewport, const std::vector<ContentMark>& marks,
                                const FitMargins& margins) {
  const Framing f(camera, viewport, marks, margins);
  const std::optional<double> lambda = f.smallest();
  if (!lambda) return std::nullopt;
  return f.scale_at(*lambda);
}

bool fit_camera(Camera& camera, const Viewport& viewport, const std::vector<ContentMark>& marks,
                const FitMargins& margins, std::optional<double> scale) {
  const Framing f(camera, viewport, marks, margins);
  const std::optional<double> lambda = scale ? std::optional<double>(f.lambda_for(*scale)) : f.smallest();
  if (!lambda || !f.fits(*lambda)) return false;
  f.apply(camera, *lambda);
  return true;
}

FitMargins panel_margins(const Panel& panel, double px_per_pt, double margin_px) {
  FitMargins m{margin_px, margin_px, margin_px, margin_px};
  for (const Label& l : panel.labels) {
    if (!l.in_pixels) continue;  // the tag: the content starts below it
    const Vec2 o = label_origin(l, label_anchor_px(l, ViewTransform{}), px_per_pt);
    m.top = std::max(m.top, o.y() - panel.viewport.y + l.bitmap.height + 0.5 * margin_px);
  }
  return m;
}

bool fit_panel_to_content(Panel& panel, double px_per_pt, double margin_px) {
  return fit_panels_to_content({&panel}, px_per_pt, margin_px);
}

bool fit_panels_to_content(const std::vector<Panel*>& steps, double px_per_pt, double margin_px) {
  if (steps.empty()) return false;
  Panel& first = *steps.front();
  const FitMargins m = panel_margins(first, px_per_pt, margin_px);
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
