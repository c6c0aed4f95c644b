// The axis_of_motion item: the geometry of the axis of a rigid motion, Fig. 6.2
// (notes §6): r through O, the plane sigma, P rotated to P' and moved to P'' on
// the axis a, and o' split into its parts along r and in sigma.
#include <algorithm>

#include "geometry/angle_axis.h"
#include "scene/item_marks.h"
#include "scene/style.h"

namespace geofig::scene::item_marks {

namespace g = geofig::geometry;

void axis_of_motion(Reader& r, const YAML::Node& n, const Common& c, const StyleSpec& s, PanelSpec& panel) {
  const Record& a = record_of(r, n, {"axis of motion"});
  auto v = [&](const char* f) { return std::get<Vec3>(*a.field(f)); };
  const Vec3 d = v("direction"), P = v("P"), P1 = v("P_rotated"), P2 = v("P_moved");
  const double size = std::max({P.norm(), P1.norm(), 0.5});
  const double up = std::max(P2.dot(d), 0.0) + 0.8 * size, down = 0.6 * size;
  Common axis = c;
  axis.width = 1.0f;
  LineMark r_line = line({-down * d, up * d}, axis, s);
  r_line.color = Color{0.45f, 0.45f, 0.45f, 1};
  r_line.dash = {5, 2, 1, 2};
  r_line.label.reset();
  panel.lines.push_back(r_line);
  panel.texts.push_back(text_mark(up * d, default_label("r", Placement::above), r_line.color));
  LineMark a_line = line({P - down * d, P + up * d}, axis, s);
  a_line.color = palette_color("red");
  a_line.label.reset();
  panel.lines.push_back(a_line);
  panel.texts.push_back(text_mark(P + up * d, default_label("a", Placement::above), a_line.color));
  const double extent = 1.5 * size;
  // sigma: the plane through O perpendicular to r
  SurfaceMark sigma;
  sigma.shape = Shape::disc;
  sigma.center = Vec3::Zero();
  sigma.axis = d;
  sigma.radius = extent;
  sigma.color = with_alpha(palette_color("sky"), 0.25);
  sigma.lit = false;
  sigma.outline = true;
  panel.surfaces.push_back(sigma);
  const Vec3 rim = (P.norm() > 1e-9 ? Vec3(-P.normalized()) : Vec3(d.unitOrthogonal())) * extent;
  panel.texts.push_back(text_mark(rim, default_label("\\sigma", Placement::below_right), Color{0.2f, 0.4f, 0.6f, 1}));
  auto point = [&](const Vec3& p, const char* tex, Placement pl) {
    PointMark m;
    m.at = p;
    m.radius_pt = 2.4f;
    m.label = default_label(tex, pl);
    panel.points.push_back(m);
  };
  point(Vec3::Zero(), "O", Placement::below_left);
  point(P, "P", Placement::below_right);
  point(P1, "P'", Placement::below_left);
  point(P2, "P''", Placement::above_left);
  // P -> P': the rotation in sigma about O
  const double angle = std::get<double>(*a.field("angle"));
  if (P.norm() > 1e-9 && angle > 1e-9) {
    LineMark arc = line({}, c, s);
    arc.arc = ArcPath{*g::arc_of_point(P, Vec3::Zero(), d, angle), 48};
    arc.dash = {2.5f, 1.5f};
    arc.label.reset();
    panel.lines.push_back(arc);
  }
  const Color blue{0.12f, 0.37f, 0.75f, 1};
  Common ac = c;
  ac.color = blue;
  panel.arrows.push_back(arrow(Vec3::Zero(), v("o_prime"), ac, s, default_label("\\vec{o}'", Placement::above)));
  ac.color = palette_color("green");
  ac.width = 0.8f;
  panel.arrows.push_back(arrow(Vec3::Zero(), v("o_prime_r"), ac, s, default_label("\\vec{o}'_r", Placement::left)));
  panel.arrows.push_back(arrow(Vec3::Zero(), v("o_prime_sigma"), ac, s, default_label("\\vec{o}'_\\sigma", Placement::below)));
  ac.color = blue;
  ac.width = 1.0f;
  panel.arrows.push_back(arrow(P1, P2, ac, s, std::nullopt));  // P' + o' = P''
}

}  // namespace geofig::scene::item_marks
