#include "scene/plane_view.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace geofig::scene {

namespace {

// What the panel draws, reduced to the box of its points and the directions
// that must lie along ez (the normals of its flat round shapes): the plane
// takes the panel where the box is flat — as thin in z as 1 % of its width in
// x or y, a backdrop laid a hair below the ink included — and every normal is ±ez.
struct PlaneTest {
  Vec3 low = Vec3::Constant(std::numeric_limits<double>::infinity());
  Vec3 high = -low;
  bool depth = false;  // a normal off ez

  void point(const Vec3& p) {
    low = low.cwiseMin(p);
    high = high.cwiseMax(p);
  }
  // A direction that must be ±ez: its part in the plane, relative to its length.
  void normal(const Vec3& n) {
    const double len = n.norm();
    if (!(len > 0) || n.head<2>().norm() > 1e-9 * len) depth = true;
  }
  void label(const std::optional<Vec3>& anchor) {
    if (anchor) point(*anchor);
  }
  bool flat() const {
    const Vec3 extent = high - low;
    const double width = std::max(extent.x(), extent.y());
    return !depth && width > 0 && extent.z() <= kFlatness * width;
  }
  static constexpr double kFlatness = 0.01;
};

bool draws_nothing(const PanelSpec& p) {
  return p.arrows.empty() && p.points.empty() && p.lines.empty() && p.surfaces.empty() && p.meshes.empty() &&
         p.texts.empty();
}

}  // namespace

bool lies_in_plane(const PanelSpec& panel) {
  if (draws_nothing(panel)) return false;  // nothing to see: no view is better than the other
  if (!panel.meshes.empty()) return false;  // a body has depth
  PlaneTest t;
  for (const ArrowMark& a : panel.arrows) {
    t.point(a.from);
    t.point(a.to);
    t.label(a.label_anchor);
  }
  for (const PointMark& p : panel.points) t.point(p.at);
  for (const LineMark& l : panel.lines) {
    for (const Vec3& p : l.points) t.point(p);
    if (l.arc) {
      // An arc lies in the plane through its centre perpendicular to its axis (eq. 7.12).
      t.point(l.arc->arc.center);
      t.normal(l.arc->arc.axis);
    }
    t.label(l.label_anchor);
  }
  for (const SurfaceMark& s : panel.surfaces) {
    switch (s.shape) {
      case Shape::parallelogram:
        t.point(s.origin);
        t.point(s.origin + s.u);
        t.point(s.origin + s.v);
        break;
      case Shape::disc:
        for (const Vec3& d : {Vec3(0, 0, 0), Vec3(s.radius, 0, 0), Vec3(-s.radius, 0, 0), Vec3(0, s.radius, 0),
                              Vec3(0, -s.radius, 0)}) {
          t.point(s.center + d);  // its box, about ez
        }
        t.normal(s.axis);
        break;
      case Shape::sphere:
      case Shape::hemisphere:
      case Shape::cylinder_band:
      case Shape::cone:
        return false;  // solids and bands of space
    }
  }
  for (const TextMark& x : panel.texts) t.point(x.at);
  return t.flat();
}

CameraSpec space_default_camera() {
  CameraSpec c;
  c.choice = CameraChoice::space_default;
  return c;
}

CameraSpec plane_default_camera(double dpi) {
  CameraSpec c;
  c.choice = CameraChoice::plane_default;
  c.projection = ProjectionKind::orthographic;
  c.eye = Vec3(0, 0, 10);
  c.target = Vec3::Zero();
  c.up = Vec3::UnitY();
  c.fit_margin_px = default_fit_margin_px(dpi);
  return c;
}

void choose_default_views(Figure& f, bool animated) {
  for (PanelSpec& p : f.panels) {
    if (p.camera.choice == CameraChoice::written) continue;
    p.camera = !animated && lies_in_plane(p) ? plane_default_camera(f.dpi) : space_default_camera();
  }
}

void agree_default_views(std::vector<Figure>& steps) {
  if (steps.empty()) return;
  for (size_t i = 0; i < steps.front().panels.size(); ++i) {
    // A step that draws nothing in the panel has no say; the others must all be of the plane.
    bool plane = false, space = false;
    for (const Figure& s : steps) {
      if (i >= s.panels.size() || draws_nothing(s.panels[i])) continue;
      plane = plane || s.panels[i].camera.choice == CameraChoice::plane_default;
      space = space || s.panels[i].camera.choice == CameraChoice::space_default;
    }
    if (!plane) continue;
    for (Figure& s : steps) {
      if (i < s.panels.size() && s.panels[i].camera.choice != CameraChoice::written) {
        s.panels[i].camera = space ? space_default_camera() : plane_default_camera(s.dpi);
      }
    }
  }
}

}  // namespace geofig::scene
