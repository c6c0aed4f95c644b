// Robots and their screws: a serial chain drawn from its `robot` object (links,
// joint axes, link frames), a screw axis (line, direction, pitch, helix) and
// an ellipsoid by its principal axes (a manipulability ellipsoid, Lynch &
// Park § 5.4). Each is drawn with the marks the other items use: lines,
// arrows, points and labels.
#include "scene/item_kind.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "geometry/angle_axis.h"
#include "geometry/ellipsoid.h"
#include "geometry/tolerance.h"
#include "geometry/twist.h"
#include "geometry/twist_exponential.h"
#include "scene/objects.h"
#include "scene/style.h"

namespace geofig::scene {

namespace {

namespace g = geofig::geometry;
using namespace item_marks;

Motion motion_field(const Record& rec, const std::string& f) { return std::get<Motion>(*rec.field(f)); }

// The robot an item names, or one written inline.
Record robot_of(ItemContext& x, const YAML::Node& n) {
  if (n.IsScalar()) return record_of(x.r, n, {"robot"});
  return object_record(x.r, "robot", n);
}

// Which frames to draw: `frames: all`, `none`, or a list of frame numbers 0..n.
std::vector<size_t> frames_to_draw(const Reader& r, const YAML::Node& n, size_t joints) {
  std::vector<size_t> out;
  if (!n || (n.IsScalar() && n.Scalar() == "all")) {
    for (size_t i = 0; i <= joints; ++i) out.push_back(i);
  } else if (n.IsScalar() && n.Scalar() == "none") {
  } else if (n.IsSequence()) {
    for (const auto& k : n) out.push_back(size_t(r.whole(k, 0, int(joints), "a frame number")));
  } else {
    r.fail(n, "frames is all, none or a list of frame numbers from 0 to " + std::to_string(joints));
  }
  return out;
}

// Three arrows along the frame's axes, x red, y green, z blue (the colours
// robotics texts give them), a point at its origin and its label {i}. In the
// colorblind theme each axis also carries its letter, x, y or z, so that
// which is which does not rest on telling red from green.
void draw_frame(const Motion& f, double scale, std::optional<LabelSpec> label, const Common& c, const StyleSpec& s,
                PanelSpec& panel) {
  const char* colours[] = {"red", "green", "blue"};
  const char* letters[] = {"x", "y", "z"};
  for (int k = 0; k < 3; ++k) {
    Common ac = c;
    ac.color = palette_color(colours[k]);
    ac.width = c.width.value_or(0.9f);
    std::optional<LabelSpec> letter;
    if (s.theme == Theme::colorblind) letter = LabelSpec{letters[k], Placement::automatic, {}, std::nullopt};
    panel.arrows.push_back(arrow(f.o_prime, f.o_prime + scale * f.R.col(k), ac, s, letter));
  }
  PointMark p;
  p.at = f.o_prime;
  p.color = Color{0, 0, 0, 1};
  p.radius_pt = 2.0f;
  p.label = std::move(label);
  panel.points.push_back(p);
}

void build_robot(ItemContext& x) {
  [[maybe_unused]] auto& [r, item, spec, kind, c, s, panel, figure, at] = x;
  const Record rob = robot_of(x, spec);
  const size_t n = size_t(std::get<double>(*rob.field("joints")));
  std::vector<Motion> frames;
  for (size_t i = 0; i <= n; ++i) frames.push_back(motion_field(rob, "frame_" + std::to_string(i)));
  double reach = 0;
  for (size_t i = 1; i <= n; ++i) reach = std::max(reach, (frames[i].o_prime - frames[i - 1].o_prime).norm());
  const double scale = item["frame_scale"] ? r.number(item["frame_scale"]) : std::max(0.25 * reach, 0.1);
  if (!(scale > 0)) r.fail(item["frame_scale"], "frame_scale is a positive number");
  // Links: from origin i-1 to origin i along the common normal's foot, so the
  // offset d along z (standard) or a along x (modified) shows as a corner.
  const std::string convention = std::get<std::string>(*rob.field("convention"));
  const bool standard = convention == "standard";
  Common lc = c;
  lc.width = c.width.value_or(2.4f);
  if (!c.has_color) lc.color = palette_color("gray");
  for (size_t i = 1; i <= n; ++i) {
    const Vec3 o0 = frames[i - 1].o_prime, o1 = frames[i].o_prime;
    const Vec3 along = frames[i - 1].R.col(standard ? 2 : 0);
    // A URDF's joints have no common normals: its links are straight.
    const Vec3 corner = convention == "urdf" ? o0 : Vec3(o0 + along.dot(o1 - o0) * along);
    LineMark l = line({o0, corner, o1}, lc, s);
    l.label.reset();
    panel.lines.push_back(l);
  }
  // A URDF's visual meshes, where it has them (`meshes: false` leaves them out).
  const Value* meshes = rob.field("meshes");
  if (meshes && (!item["meshes"] || r.boolean(item["meshes"]))) {
    for (size_t k = 1; k <= size_t(std::get<double>(*meshes)); ++k) {
      const std::string m = "mesh_" + std::to_string(k);
      MeshMark mark;
      mark.file = std::get<std::string>(*rob.field(m + "_file"));
      mark.at = r.at(spec);
      const Motion pose = motion_field(rob, m + "_pose");
      mark.R = pose.R;
      mark.t = pose.o_prime;
      mark.scale = std::get<double>(*rob.field(m + "_scale"));
      mark.color = c.has_color ? c.color : Color{0.78f, 0.74f, 0.68f, 1};
      mark.outline = c.outline;
      panel.meshes.push_back(mark);
      figure.loaded_files.push_back(mark.file);
    }
  }
  // Joint axes: a dash-dotted line through each joint along its axis.
  if (!item["axes"] || r.boolean(item["axes"])) {
    for (size_t k = 1; k <= n; ++k) {
      const Vec3 p = std::get<Vec3>(*rob.field("axis_" + std::to_string(k) + "_point"));
      const Vec3 d = std::get<Vec3>(*rob.field("axis_" + std::to_string(k) + "_direction"));
      Common ac = c;
      ac.width = 0.8f;
      LineMark l = line({p - 1.2 * scale * d, p + 1.6 * scale * d}, ac, s);
      l.color = Color{0.35f, 0.35f, 0.35f, 1};
      l.dash = {5, 2, 1, 2};
      l.label.reset();
      panel.lines.push_back(l);
    }
  }
  const bool labelled = !item["frame_labels"] || r.boolean(item["frame_labels"]);
  for (size_t i : frames_to_draw(r, item["frames"], n)) {
    std::optional<LabelSpec> l;
    if (labelled) l = default_label("\\{" + std::to_string(i) + "\\}", Placement::below_left);
    draw_frame(frames[i], scale, l, c, s, panel);
  }
}

// A twist from `screw:` {omega, v}, {q, s, h} or {motion}: the unit screw,
// and for a motion the angle (or distance) it turns (slides) through.
struct ScrewSpec {
  g::ScrewAxis axis;
  double amount = 0;  // theta of a motion's exponential coordinates; 0 otherwise
};

ScrewSpec screw_spec(const Reader& r, const YAML::Node& n) {
  if (!n.IsMap()) r.fail(n, "a screw is {omega: .., v: ..}, {q: .., s: .., h: ..} or {motion: m}");
  r.check_keys(n, {"omega", "v", "q", "s", "h", "motion"}, "screw");
  const int ways = int(bool(n["omega"]) || bool(n["v"])) + int(bool(n["s"])) + int(bool(n["motion"]));
  if (ways != 1) r.fail(n, "a screw is given one way: by its twist (omega, v), its axis (q, s, h) or a motion");
  if (n["s"]) {
    auto s = g::unit_axis(r.vector(n["s"]));
    if (!s) r.fail(n["s"], s.error().message);
    const Vec3 q = n["q"] ? r.vector(n["q"]) : Vec3(Vec3::Zero());
    if (n["h"] && n["h"].IsScalar() && (n["h"].Scalar() == "inf" || n["h"].Scalar() == "infinity"))
      return ScrewSpec{g::ScrewAxis{q, *s, 0, true}, 0};
    return ScrewSpec{g::ScrewAxis{q, *s, n["h"] ? r.number(n["h"]) : 0.0, false}, 0};
  }
  if (n["q"] || n["h"]) r.fail(n["q"] ? n["q"] : n["h"], "q and h go with s, the screw's direction");
  g::Twist V;
  double amount = 0;
  if (n["motion"]) {
    V = g::log_motion(motion_of(r, n["motion"]));  // exponential coordinates S theta (MR § 3.3.3.2)
    amount = V.omega.norm() > 0 ? V.omega.norm() : V.v.norm();
  } else {
    V = g::Twist{n["omega"] ? r.vector(n["omega"]) : Vec3(Vec3::Zero()), n["v"] ? r.vector(n["v"]) : Vec3(Vec3::Zero())};
  }
  const auto sm = g::screw_from_twist(V);
  if (!sm) r.fail(n, sm.error().message + (n["motion"] ? " (the motion is the identity)" : ""));
  return ScrewSpec{sm->axis, amount};
}

// The pitch to two decimals, without trailing zeros: 0.25, 0.5, 0.
std::string pitch_text(double v) {
  std::ostringstream o;
  o.setf(std::ios::fixed);
  o.precision(2);
  o << (std::abs(v) < 0.005 ? 0.0 : v);
  std::string t = o.str();
  while (t.back() == '0') t.pop_back();
  if (t.back() == '.') t.pop_back();
  return t;
}

void build_screw(ItemContext& x) {
  [[maybe_unused]] auto& [r, item, spec, kind, c, s, panel, figure, at] = x;
  const ScrewSpec sc = screw_spec(r, spec);
  const g::ScrewAxis& a = sc.axis;
  const double length = item["length"] ? r.number(item["length"]) : 3.0;
  if (!(length > 0)) r.fail(item["length"], "length is a positive number");
  const Color axis_colour = c.has_color ? c.color : palette_color("red");
  // How far along the axis the helix climbs (h per radian), for the axis to reach past it.
  const bool helix = !a.translation && item["helix"] && r.boolean(item["helix"]);
  double sweep = sc.amount > 0 ? sc.amount : 2 * kPi * 1.5;
  if (item["turns"]) {
    sweep = 2 * kPi * r.number(item["turns"]);
    if (!(sweep > 0) || sweep > 2 * kPi * 20) r.fail(item["turns"], "turns is a number above 0 and at most 20");
  }
  const double rise = helix ? a.h * sweep : 0.0;
  const double lo = std::min(-0.5 * length, std::min(0.0, rise) - 0.15 * length);
  const double hi = std::max(0.5 * length, std::max(0.0, rise) + 0.15 * length);
  // The axis: a dash-dotted line through q, and an arrow along s from q.
  Common lc = c;
  lc.width = c.width.value_or(1.0f);
  LineMark l = line({a.q + lo * a.s, a.q + hi * a.s}, lc, s);
  l.color = axis_colour;
  l.dash = {6, 2, 1, 2};
  l.label.reset();
  panel.lines.push_back(l);
  Common ac = c;
  ac.color = axis_colour;
  ac.width = c.width.value_or(1.4f);
  std::optional<LabelSpec> label = c.label;
  if (!label && (!item["pitch_label"] || r.boolean(item["pitch_label"])))
    label = default_label(a.translation ? "h = \\infty" : "h = " + pitch_text(a.h), Placement::right);
  panel.arrows.push_back(arrow(a.q, a.q + 0.3 * length * a.s, ac, s, label));
  PointMark p;
  p.at = a.q;
  p.color = axis_colour;
  p.radius_pt = 2.2f;
  if (item["point_label"]) p.label = r.label(item["point_label"], Placement::below_left);
  panel.points.push_back(p);
  // The helix a point at `helix_radius` from the axis follows (x -> e^[S]phi x,
  // a turn and a slide of h per radian), with an arrowhead at its end.
  if (!helix) return;
  const double radius = item["helix_radius"] ? r.number(item["helix_radius"]) : 0.15 * length;
  if (!(radius > 0)) r.fail(item["helix_radius"], "helix_radius is a positive number");
  const g::Twist S = g::twist_from_screw(a);
  const Vec3 start = a.q + radius * a.s.unitOrthogonal();
  const int samples = std::max(24, int(std::ceil(sweep / (2 * kPi) * 72)));
  std::vector<Vec3> pts;
  for (int i = 0; i <= samples; ++i) {
    const Motion m = g::exp_screw(S, sweep * i / samples);
    pts.push_back(m.R * start + m.o_prime);
  }
  Common hc = c;
  hc.width = c.width.value_or(0.9f);
  LineMark h = line(pts, hc, s);
  h.color = axis_colour;
  h.head = true;
  h.label.reset();
  panel.lines.push_back(h);
}

void build_ellipsoid(ItemContext& x) {
  [[maybe_unused]] auto& [r, item, spec, kind, c, s, panel, figure, at] = x;
  if (!spec.IsMap()) r.fail(spec, "an ellipsoid is {matrix: A, center: c} or {robot: arm, part: linear|angular}");
  r.check_keys(spec, {"matrix", "center", "robot", "part", "scale"}, "ellipsoid");
  if (bool(spec["matrix"]) == bool(spec["robot"])) r.fail(spec, "an ellipsoid is given by a matrix or by a robot, one of them");
  Mat3 A;
  Vec3 centre = spec["center"] ? r.vector(spec["center"]) : Vec3(Vec3::Zero());
  // Where a bad matrix is reported: at the matrix, or at the robot.
  const YAML::Node where = spec["matrix"] ? spec["matrix"] : spec["robot"];
  if (spec["robot"]) {
    const Record rob = robot_of(x, spec["robot"]);
    const std::string part = spec["part"] ? r.word(spec["part"]) : "linear";
    if (part != "linear" && part != "angular") r.fail(spec["part"], "part is linear (J_v J_v^T) or angular (J_w J_w^T)");
    A = std::get<Mat3>(*rob.field(part + "_manipulability"));
    if (!spec["center"]) centre = motion_field(rob, "end_effector").o_prime;
  } else {
    if (spec["part"]) r.fail(spec["part"], "part goes with robot");
    A = r.matrix(spec["matrix"]);
  }
  const double scale = spec["scale"] ? r.number(spec["scale"]) : 1.0;
  if (!(scale > 0)) r.fail(spec["scale"], "scale is a positive number");
  const auto pa = g::principal_axes(A);
  if (!pa) r.fail(where, pa.error().message);
  const Vec3 semi = scale * pa->semi_axes;
  if (semi.maxCoeff() < g::kZeroLength) r.fail(where, "the matrix is zero: the ellipsoid is a point");
  const Color colour = c.has_color ? c.color : palette_color("purple");
  Common ec = c;
  ec.width = c.width.value_or(1.0f);
  // The three principal sections: the ellipses in the planes of two axes.
  for (int k = 0; k < 3; ++k) {
    const int i = (k + 1) % 3, j = (k + 2) % 3;
    if (semi(i) < g::kZeroLength || semi(j) < g::kZeroLength) continue;  // flat: no ellipse in this plane
    std::vector<Vec3> pts;
    for (int t = 0; t < 96; ++t) {
      const double phi = 2 * kPi * t / 96;
      pts.push_back(centre + semi(i) * std::cos(phi) * pa->axes.col(i) + semi(j) * std::sin(phi) * pa->axes.col(j));
    }
    LineMark l = line(pts, ec, s);
    l.closed = true;
    l.color = colour;
    l.label.reset();
    panel.lines.push_back(l);
  }
  // The principal semi-axes, labelled by the item's labels in increasing length.
  for (int k = 0; k < 3; ++k) {
    if (semi(k) < g::kZeroLength) continue;
    std::optional<LabelSpec> l;
    if (size_t(k) < c.labels.size()) l = c.labels[size_t(k)];
    Common ac = c;
    ac.color = colour;
    ac.width = c.width.value_or(1.0f);
    panel.arrows.push_back(arrow(centre, centre + semi(k) * pa->axes.col(k), ac, s, l));
  }
}

}  // namespace

std::vector<ItemKind> robot_kinds() {
  return {
      {"robot", {"frames", "frame_scale", "axes", "frame_labels", "meshes"}, build_robot},
      {"screw", {"label", "length", "helix", "helix_radius", "turns", "pitch_label", "point_label"}, build_screw},
      {"ellipsoid", {"labels"}, build_ellipsoid},
  };
}

}  // namespace geofig::scene
