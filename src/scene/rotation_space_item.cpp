// The rotation_space item: the three diagrams of the rotation space of Fig. 7.2
// (notes §7): the cylinder of [theta, v], the disc and cones of Euler vectors
// theta v, the ball of radius pi, and the (hemi)sphere of unit quaternions.
#include <algorithm>
#include <cmath>

#include "geometry/angle_axis.h"
#include "geometry/quaternion.h"
#include "geometry/rotation_space.h"
#include "scene/item_marks.h"
#include "scene/style.h"

namespace geofig::scene::item_marks {

namespace g = geofig::geometry;

namespace {

// A colour per rotation, the same for every point that stands for it: the
// hue follows the direction of the canonical quaternion's vector part and
// the saturation the angle, so the identity is grey wherever it appears,
// [theta, v] and [-theta, -v] agree, and rotations by pi about v and -v agree.
Color rotation_color(double theta, double phi) {
  const g::Quaternion q =
      g::canonical_quaternion(g::quaternion_from_angle_axis({theta, Vec3(std::cos(phi), std::sin(phi), 0.0)}));
  const double angle = 2 * std::acos(std::clamp(q(0), -1.0, 1.0));
  const double h = std::fmod(std::atan2(q(2), q(1)) / (2 * kPi) + 1.0, 1.0) * 6.0;
  const double sat = std::clamp(angle / kPi, 0.0, 1.0), v = 0.85 - 0.25 * sat;
  const double c = v * sat, x = c * (1 - std::abs(std::fmod(h, 2.0) - 1)), m = v - c;
  const double table[6][3] = {{c, x, 0}, {x, c, 0}, {0, c, x}, {0, x, c}, {x, 0, c}, {c, 0, x}};
  const int sector = std::clamp(int(h), 0, 5);
  return Color{float(table[sector][0] + m), float(table[sector][1] + m), float(table[sector][2] + m), 1};
}

}  // namespace

void rotation_space(Reader& r, const YAML::Node& spec, const Common& c, const StyleSpec& s, PanelSpec& panel) {
  r.check_keys(spec, {"diagram", "samples", "angles"}, "rotation_space");
  if (!spec["diagram"]) r.fail(spec, "rotation_space needs its diagram: cylinder, disc or sphere");
  const std::string d = r.word(spec["diagram"]);
  const int n_axes = spec["samples"] ? r.whole(spec["samples"], 2, 64, "samples") : 8;
  const std::vector<double> angles = {-0.75 * kPi, -0.5 * kPi, -0.25 * kPi, 0.25 * kPi, 0.5 * kPi, 0.75 * kPi, kPi};
  auto axis_at = [&](int k) {
    const double phi = 2 * kPi * k / n_axes;
    return std::pair{phi, Vec3(std::cos(phi), std::sin(phi), 0.0)};
  };
  Common thin = c;
  thin.width = 0.5f;
  thin.color = Color{0.35f, 0.35f, 0.35f, 1};
  auto add_point = [&](const Vec3& p, Color col) {
    PointMark m;
    m.at = p;
    m.color = col;
    m.radius_pt = c.radius_pt.value_or(2.4f);
    m.hidden = HiddenStyle::faded;
    panel.points.push_back(m);
  };
  auto circle = [&](double radius, double z, Color col, float width, std::vector<float> dash) {
    LineMark l;
    l.arc = ArcPath{*g::circle_arc(Vec3(0, 0, z), Vec3::UnitZ(), Vec3::UnitX(), radius, 2 * kPi), 128};
    l.color = col;
    l.width_pt = width;
    l.dash = std::move(dash);
    l.hidden = HiddenStyle::dashed;
    panel.lines.push_back(l);
  };
  // Every surface of these diagrams is centred on the identity, the origin of the parameter space.
  auto centered_surface = [](Shape shape, Vec3 axis, double radius, Color col) {
    SurfaceMark m;
    m.shape = shape;
    m.center = Vec3::Zero();
    m.axis = axis;
    m.radius = radius;
    m.color = col;
    return m;
  };
  const Color blue = palette_color("blue"), red = palette_color("red"), green = palette_color("green");
  if (d == "cylinder") {
    const auto D = g::RotationDiagram::cylinder;
    SurfaceMark band = centered_surface(Shape::cylinder_band, Vec3::UnitZ(), 1,
                                        with_alpha(palette_color("sky"), c.opacity.value_or(0.22)));
    band.z0 = -kPi;
    band.z1 = kPi;
    band.lit = true;
    band.outline = true;
    band.outline_hidden = HiddenStyle::dashed;
    panel.surfaces.push_back(band);
    circle(1, 0, blue, 1.4f, {});  // theta = 0: every point is the identity
    for (int k = 0; k < n_axes; ++k) {
      const auto [phi, v] = axis_at(k);
      for (double t : angles) add_point(g::diagram_point(D, {t, v}), rotation_color(t, phi));
      // [0, v]: the identity, one colour for all of them
      add_point(g::diagram_point(D, {0.0, v}), rotation_color(0.0, phi));
    }
    // Opposite points of the top rim are the same rotation: joined.
    for (int k = 0; k < n_axes / 2; ++k) {
      const auto [phi, v] = axis_at(k);
      LineMark l = line({Vec3(v.x(), v.y(), kPi), Vec3(-v.x(), -v.y(), kPi)}, thin, s);
      l.dash = {2.0f, 1.5f};
      panel.lines.push_back(l);
    }
    const auto [phi0, v0] = axis_at(1);
    (void)phi0;
    ArrowMark a = arrow(Vec3::Zero(), Vec3(v0.x(), v0.y(), 0.5 * kPi), c, s, default_label("[\\theta, \\vec{v}]", Placement::right));
    a.color = Color{0, 0, 0, 1};
    panel.arrows.push_back(a);
    LineMark z = line({Vec3(0, 0, -kPi - 0.4), Vec3(0, 0, kPi + 0.6)}, thin, s);
    z.hidden = HiddenStyle::dashed;
    panel.lines.push_back(z);
    panel.texts.push_back(text_mark(Vec3(0, 0, kPi + 0.6), default_label("\\theta", Placement::above), Color{0, 0, 0, 1}));
    panel.texts.push_back(text_mark(Vec3(-1, 0, kPi), default_label("\\pi", Placement::left), Color{0, 0, 0, 1}));
    panel.texts.push_back(text_mark(Vec3(-1, 0, -kPi), default_label("-\\pi", Placement::left), Color{0, 0, 0, 1}));
    panel.texts.push_back(text_mark(Vec3(-1, 0, 0), default_label("\\mathrm{identity}", Placement::left), blue));
  } else if (d == "disc") {
    const auto K = g::RotationDiagram::cone, D = g::RotationDiagram::disc;
    SurfaceMark disc = centered_surface(Shape::disc, Vec3::UnitZ(), kPi, with_alpha(red, c.opacity.value_or(0.18)));
    disc.lit = false;
    panel.surfaces.push_back(disc);
    circle(kPi, 0, red, 1.4f, {});
    for (double sign : {1.0, -1.0}) {  // the two halves of the cone [theta, theta v]
      SurfaceMark cone = centered_surface(Shape::cone, Vec3(0, 0, sign), kPi,
                                          with_alpha(palette_color("sky"), 0.16));
      cone.z0 = 0;
      cone.z1 = kPi;
      cone.outline = true;
      cone.outline_hidden = HiddenStyle::dashed;
      panel.surfaces.push_back(cone);
    }
    for (int k = 0; k < n_axes; ++k) {
      const auto [phi, v] = axis_at(k);
      for (double t : angles) {
        const Color col = rotation_color(t, phi);
        add_point(g::diagram_point(K, {t, v}), col);
        add_point(g::diagram_point(D, {t, v}), col);  // its Euler vector on the disc
      }
    }
    add_point(Vec3::Zero(), rotation_color(0, 0));
    for (int k = 0; k < n_axes / 2; ++k) {  // opposite boundary points: the same rotation by pi
      const auto [phi, v] = axis_at(k);
      LineMark l = line({kPi * v, -kPi * v}, thin, s);
      l.dash = {2.0f, 1.5f};
      panel.lines.push_back(l);
    }
    panel.texts.push_back(text_mark(Vec3(kPi, 0, 0), default_label("\\pi", Placement::below_right), red));
    panel.texts.push_back(text_mark(Vec3(0, kPi, kPi), default_label("[\\theta, \\theta\\vec{v}]", Placement::right), Color{0, 0, 0, 1}));
  } else if (d == "ball") {
    // Euler vectors theta v of rotations about any axis fill the ball of radius pi;
    // opposite points of its boundary sphere are one rotation by pi.
    SurfaceMark ball = centered_surface(Shape::sphere, Vec3::Zero(), kPi, with_alpha(red, c.opacity.value_or(0.12)));
    panel.surfaces.push_back(ball);
    const int rings = std::max(2, n_axes / 2);
    for (int i = 1; i < rings; ++i) {
      const double polar = kPi * i / rings;
      for (int k = 0; k < n_axes; ++k) {
        const double az = 2 * kPi * k / n_axes;
        const Vec3 v(std::sin(polar) * std::cos(az), std::sin(polar) * std::sin(az), std::cos(polar));
        for (double t : {0.5 * kPi, kPi}) {
          const g::Quaternion q = g::canonical_quaternion(g::quaternion_from_angle_axis({t, v}));
          const double hue = std::fmod(std::atan2(q(2), q(1)) / (2 * kPi) + 1.0, 1.0);
          const Color col = rotation_color(t, 2 * kPi * hue);
          add_point(t * v, col);
          if (t == kPi) add_point(-t * v, col);  // the same rotation on the far side
        }
      }
    }
    add_point(Vec3::Zero(), rotation_color(0, 0));
    panel.texts.push_back(text_mark(Vec3(0, 0, kPi), default_label("\\pi", Placement::above), red));
  } else if (d == "sphere" || d == "hemisphere") {
    const auto S = g::RotationDiagram::sphere;
    const bool whole = d == "sphere";
    for (double sign : whole ? std::vector<double>{1.0, -1.0} : std::vector<double>{1.0}) {
      // a hemisphere on this side
      SurfaceMark h = centered_surface(Shape::hemisphere, Vec3(0, 0, sign), 1,
                                       with_alpha(sign > 0 ? blue : green, c.opacity.value_or(0.2)));
      h.outline = false;
      panel.surfaces.push_back(h);
    }
    circle(1, 0, Color{0.3f, 0.3f, 0.3f, 1}, 0.7f, {});
    for (int k = 0; k < n_axes; ++k) {
      const auto [phi, v] = axis_at(k);
      for (double t : angles) {
        const Color col = rotation_color(t, phi);
        const Vec3 q = g::diagram_point(S, {t, v});
        add_point(q, col);
        if (!whole) continue;
        add_point(g::antipode(q), col);  // -q: the same rotation
        if (t == 0.5 * kPi || t == kPi) {
          LineMark l = line({q, g::antipode(q)}, thin, s);
          l.width_pt = 0.4f;
          panel.lines.push_back(l);
        }
      }
    }
    add_point(Vec3(0, 0, 1), rotation_color(0, 0));
    panel.texts.push_back(text_mark(Vec3(0, 0, 1), default_label("\\mathrm{identity}", Placement::above), Color{0, 0, 0, 1}));
    if (whole) {
      add_point(Vec3(0, 0, -1), rotation_color(0, 0));
      panel.texts.push_back(text_mark(Vec3(0, 0, -1), default_label("-q", Placement::below), green));
    }
  } else {
    r.fail(spec["diagram"], "diagram must be cylinder, disc, ball, sphere or hemisphere, not '" + d + "'");
  }
}

}  // namespace geofig::scene::item_marks
