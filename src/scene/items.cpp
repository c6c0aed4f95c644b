#include "scene/items.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>

#include "geometry/angle_axis.h"
#include "geometry/quaternion.h"
#include "geometry/rotation_space.h"

namespace geofig::scene {

namespace g = geofig::geometry;
constexpr double kPi = std::numbers::pi;

const std::vector<std::string>& item_kinds() {
  static const std::vector<std::string> k = {
      "vector", "arrow", "point", "segment", "polyline", "line", "plane", "sphere", "disc", "parallelogram",
      "parallelepiped", "right_angle", "arc", "label", "basis", "frame", "axis_of_motion", "rotation_space",
      "mesh", "csv_points", "trail", "free_vector", "ruler"};
  return k;
}

namespace {

// The options every item may carry, besides its kind.
struct Common {
  Color color{0, 0, 0, 1};
  bool has_color = false;
  std::optional<LabelSpec> label;
  std::vector<LabelSpec> labels;
  Placement placement = Placement::automatic;
  std::optional<Hidden> hidden;
  std::optional<float> width;
  bool dashed = false;
  bool cone = false;
  std::optional<double> opacity;
  bool outline = true;
  bool hollow = false;
  std::optional<float> radius_pt;
  bool label_at_middle = false;
};

const std::initializer_list<const char*> kCommonKeys = {"color", "label", "labels", "placement", "hidden", "width",
                                                         "dashed", "style", "opacity", "outline", "hollow", "radius",
                                                         "label_at"};

Common read_common(Reader& r, const YAML::Node& item) {
  Common c;
  if (item["color"]) {
    c.color = r.color(item["color"]);
    c.has_color = true;
  }
  if (item["placement"]) c.placement = r.placement(item["placement"]);
  if (item["label"]) c.label = r.label(item["label"], c.placement);
  if (item["labels"]) {
    if (!item["labels"].IsSequence()) r.fail(item["labels"], "labels is a list");
    for (const auto& l : item["labels"]) c.labels.push_back(r.label(l, c.placement));
  }
  if (item["hidden"]) c.hidden = r.hidden(item["hidden"]);
  if (item["width"]) c.width = float(r.number(item["width"]));
  if (item["dashed"]) c.dashed = r.boolean(item["dashed"]);
  if (item["style"]) {
    const std::string s = r.word(item["style"]);
    if (s != "flat" && s != "cone") r.fail(item["style"], "style must be flat (line art) or cone (shaded 3D)");
    c.cone = s == "cone";
  }
  if (item["opacity"]) {
    c.opacity = r.number(item["opacity"]);
    if (*c.opacity < 0 || *c.opacity > 1) r.fail(item["opacity"], "opacity is between 0 and 1");
  }
  if (item["outline"]) c.outline = r.boolean(item["outline"]);
  if (item["hollow"]) c.hollow = r.boolean(item["hollow"]);
  if (item["radius"]) c.radius_pt = float(r.number(item["radius"]));
  if (item["label_at"]) {
    const std::string w = r.word(item["label_at"]);
    if (w != "tip" && w != "middle") r.fail(item["label_at"], "label_at is tip or middle");
    c.label_at_middle = w == "middle";
  }
  return c;
}

Color with_alpha(Color c, double a) {
  c.a = float(a);
  return c;
}

std::vector<float> dash_of(const Common& c, const StyleSpec& s) {
  (void)s;
  return c.dashed ? std::vector<float>{3.0f, 2.0f} : std::vector<float>{};
}

ArrowMark arrow(const Vec3& from, const Vec3& to, const Common& c, const StyleSpec& s, std::optional<LabelSpec> label) {
  ArrowMark a;
  a.from = from;
  a.to = to;
  a.color = c.color;
  a.cone = c.cone;
  a.width_pt = c.width.value_or(float(s.arrow_pt));
  a.dash = dash_of(c, s);
  a.hidden = c.hidden.value_or(Hidden::dashed);
  a.label = std::move(label);
  a.label_at_middle = c.label_at_middle;
  return a;
}

LineMark line(std::vector<Vec3> pts, const Common& c, const StyleSpec& s) {
  LineMark l;
  l.points = std::move(pts);
  l.color = c.color;
  l.width_pt = c.width.value_or(float(s.stroke_pt));
  l.dash = dash_of(c, s);
  l.hidden = c.hidden.value_or(Hidden::dashed);
  l.label = c.label;
  return l;
}

std::vector<Vec3> vectors_of(const Reader& r, const YAML::Node& n, size_t count, const char* what) {
  if (!n.IsSequence() || n.size() != count) r.fail(n, std::string(what) + " takes " + std::to_string(count) + " vectors");
  std::vector<Vec3> v;
  for (const auto& e : n) v.push_back(r.vector(e));
  return v;
}

const Record& record_of(const Reader& r, const YAML::Node& n, std::initializer_list<const char*> kinds) {
  const Record& rec = r.object(n);
  for (const char* k : kinds) {
    if (rec.kind == k) return rec;
  }
  r.fail(n, "'" + r.word(n) + "' is " + rec.kind + ", which this item cannot draw");
}

TextMark text_mark(const Vec3& at, LabelSpec label, Color color) {
  TextMark t;
  t.at = at;
  t.label = std::move(label);
  t.color = color;
  return t;
}

LabelSpec default_label(const std::string& tex, Placement p) {
  LabelSpec l;
  l.text = tex;
  l.placement = p;
  return l;
}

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

void rotation_space(Reader& r, const YAML::Node& spec, const Common& c, const StyleSpec& s, PanelSpec& panel) {
  r.check_keys(spec, {"diagram", "samples", "angles"}, "rotation_space");
  if (!spec["diagram"]) r.fail(spec, "rotation_space needs its diagram: cylinder, disc or sphere");
  const std::string d = r.word(spec["diagram"]);
  const int n_axes = spec["samples"] ? int(r.number(spec["samples"])) : 8;
  if (n_axes < 2 || n_axes > 64) r.fail(spec["samples"], "samples is between 2 and 64");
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
    m.hidden = Hidden::faded;
    panel.points.push_back(m);
  };
  auto circle = [&](double radius, double z, Color col, float width, std::vector<float> dash) {
    LineMark l;
    for (int i = 0; i <= 128; ++i) {
      const double a = 2 * kPi * i / 128;
      l.points.push_back(Vec3(radius * std::cos(a), radius * std::sin(a), z));
    }
    l.color = col;
    l.width_pt = width;
    l.dash = std::move(dash);
    l.hidden = Hidden::dashed;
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
  const Color blue{0.12f, 0.37f, 0.75f, 1}, red{0.84f, 0.25f, 0.17f, 1}, green{0.16f, 0.6f, 0.24f, 1};
  if (d == "cylinder") {
    const auto D = g::RotationDiagram::cylinder;
    SurfaceMark band = centered_surface(Shape::cylinder_band, Vec3::UnitZ(), 1,
                                        with_alpha(Color{0.62f, 0.79f, 0.88f, 1}, c.opacity.value_or(0.22)));
    band.z0 = -kPi;
    band.z1 = kPi;
    band.lit = true;
    band.outline = true;
    band.outline_hidden = Hidden::dashed;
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
    z.hidden = Hidden::dashed;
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
      SurfaceMark cone = centered_surface(Shape::cone_surface, Vec3(0, 0, sign), kPi,
                                          with_alpha(Color{0.62f, 0.79f, 0.88f, 1}, 0.16));
      cone.z0 = 0;
      cone.z1 = kPi;
      cone.outline = true;
      cone.outline_hidden = Hidden::dashed;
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
      SurfaceMark h = centered_surface(Shape::sphere, Vec3(0, 0, sign), 1,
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
  a_line.color = Color{0.84f, 0.25f, 0.17f, 1};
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
  sigma.color = with_alpha(Color{0.62f, 0.79f, 0.88f, 1}, 0.25);
  sigma.lit = false;
  sigma.outline = true;
  panel.surfaces.push_back(sigma);
  const Vec3 rim = (P.norm() > 1e-9 ? Vec3(-P.normalized()) : Vec3(d.unitOrthogonal())) * extent;
  panel.texts.push_back(text_mark(rim, default_label("\\sigma", Placement::below_right), Color{0.2f, 0.4f, 0.6f, 1}));
  Common pc = c;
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
    LineMark arc = line(std::vector<Vec3>{}, pc, s);
    for (int i = 0; i <= 48; ++i) {
      const Mat3 Ri = g::rotation_from_angle_axis({angle * i / 48, d});
      arc.points.push_back(Ri * P);
    }
    arc.dash = {2.5f, 1.5f};
    arc.label.reset();
    panel.lines.push_back(arc);
  }
  const Color blue{0.12f, 0.37f, 0.75f, 1};
  Common ac = c;
  ac.color = blue;
  panel.arrows.push_back(arrow(Vec3::Zero(), v("o_prime"), ac, s, default_label("\\vec{o}'", Placement::above)));
  ac.color = Color{0.16f, 0.6f, 0.24f, 1};
  ac.width = 0.8f;
  panel.arrows.push_back(arrow(Vec3::Zero(), v("o_prime_r"), ac, s, default_label("\\vec{o}'_r", Placement::left)));
  panel.arrows.push_back(arrow(Vec3::Zero(), v("o_prime_sigma"), ac, s, default_label("\\vec{o}'_\\sigma", Placement::below)));
  ac.color = blue;
  ac.width = 1.0f;
  panel.arrows.push_back(arrow(P1, P2, ac, s, std::nullopt));  // P' + o' = P''
}

}  // namespace

namespace {
void add_item_marks(Reader& r, const YAML::Node& item, const StyleSpec& s, PanelSpec& panel, Figure& figure,
                    std::string& kind_out);
}  // namespace

void add_item(Reader& r, const YAML::Node& item, const StyleSpec& s, PanelSpec& panel, Figure& figure) {
  const size_t arrows = panel.arrows.size(), points = panel.points.size(), lines = panel.lines.size(),
               surfaces = panel.surfaces.size(), meshes = panel.meshes.size(), texts = panel.texts.size();
  std::string kind;
  add_item_marks(r, item, s, panel, figure, kind);
  const Position p = r.at(item);
  const std::string source = kind + " at " + p.file + ":" + std::to_string(p.line) + ":" + std::to_string(p.column);
  auto tag = [&](auto& marks, size_t from) {
    for (size_t i = from; i < marks.size(); ++i) marks[i].source = source;
  };
  tag(panel.arrows, arrows);
  tag(panel.points, points);
  tag(panel.lines, lines);
  tag(panel.surfaces, surfaces);
  tag(panel.meshes, meshes);
  tag(panel.texts, texts);
}

namespace {

void add_item_marks(Reader& r, const YAML::Node& item, const StyleSpec& s, PanelSpec& panel, Figure& figure,
                    std::string& kind_out) {
  if (!item.IsMap() || item.size() == 0) r.fail(item, "a draw item is a map such as {vector: [1, 0, 0]}");
  // The kind is the first key that is not a common option.
  std::string kind;
  YAML::Node spec, kind_node;
  for (const auto& kv : item) {
    const std::string key = kv.first.Scalar();
    bool common = false;
    for (const char* k : kCommonKeys) common |= key == k;
    if (common || key == "at") continue;
    if (!kind.empty()) break;
    kind = key;
    kind_node.reset(kv.first);
    spec.reset(kv.second);
  }
  if (kind.empty() && item["label"]) {  // a free label: `label` is then the kind, not an option
    kind = "label";
    spec.reset(item["label"]);
  }
  if (kind.empty()) r.fail(item, "the item names no kind (vector, point, basis, …)");
  kind_out = kind;
  Common c = read_common(r, item);
  auto keys = [&](std::initializer_list<const char*> extra) {
    std::vector<const char*> all(kCommonKeys);
    all.push_back(kind.c_str());
    all.push_back("at");
    for (const char* e : extra) all.push_back(e);
    for (const auto& kv : item) {
      const std::string key = kv.first.Scalar();
      bool ok = false;
      for (const char* a : all) ok |= key == a;
      if (!ok) {
        std::vector<std::string> names(all.begin(), all.end());
        const std::string guess = closest(key, names);
        r.fail(kv.first, "unknown field '" + key + "' in " + kind + (guess.empty() ? "" : "; did you mean '" + guess + "'?"));
      }
    }
  };
  const Vec3 at = item["at"] ? r.vector(item["at"]) : Vec3(Vec3::Zero());

  if (kind == "vector") {
    keys({"at"});
    panel.arrows.push_back(arrow(at, at + r.vector(spec), c, s, c.label));
  } else if (kind == "arrow") {
    keys({});
    r.check_keys(spec, {"from", "to"}, "arrow");
    if (!spec["from"] || !spec["to"]) r.fail(spec, "an arrow needs from and to");
    panel.arrows.push_back(arrow(r.vector(spec["from"]), r.vector(spec["to"]), c, s, c.label));
  } else if (kind == "point") {
    keys({});
    PointMark p;
    p.at = r.vector(spec);
    p.color = c.color;
    p.hollow = c.hollow;
    p.radius_pt = c.radius_pt.value_or(2.2f);
    p.hidden = c.hidden.value_or(Hidden::faded);
    p.label = c.label;
    panel.points.push_back(p);
  } else if (kind == "segment") {
    keys({});
    panel.lines.push_back(line(vectors_of(r, spec, 2, "segment"), c, s));
  } else if (kind == "polyline") {
    keys({"closed"});
    if (!spec.IsSequence() || spec.size() < 2) r.fail(spec, "a polyline takes at least two points");
    std::vector<Vec3> pts;
    for (const auto& p : spec) pts.push_back(r.vector(p));
    LineMark l = line(pts, c, s);
    if (item["closed"]) l.closed = r.boolean(item["closed"]);
    panel.lines.push_back(l);
  } else if (kind == "line") {
    keys({});
    r.check_keys(spec, {"through", "direction", "extent"}, "line");
    if (!spec["through"] || !spec["direction"]) r.fail(spec, "a line needs a point it passes through and a direction");
    const Vec3 p = r.vector(spec["through"]), d = r.vector(spec["direction"]);
    if (d.norm() < 1e-12) r.fail(spec["direction"], "the direction is the zero vector");
    double t0 = -2, t1 = 2;
    if (spec["extent"]) {
      if (!spec["extent"].IsSequence() || spec["extent"].size() != 2) r.fail(spec["extent"], "extent is [from, to]");
      t0 = r.number(spec["extent"][0]);
      t1 = r.number(spec["extent"][1]);
    }
    panel.lines.push_back(line({p + t0 * d, p + t1 * d}, c, s));
  } else if (kind == "plane" || kind == "parallelogram") {
    keys({"centered"});
    r.check_keys(spec, {"span"}, kind.c_str());
    const auto uv = vectors_of(r, spec["span"] ? spec["span"] : spec, 2, kind.c_str());
    Vec3 o = at;
    if (item["centered"] && r.boolean(item["centered"])) o -= 0.5 * (uv[0] + uv[1]);
    if (kind == "plane") {
      SurfaceMark m;
      m.shape = Shape::parallelogram;
      m.origin = o;
      m.u = uv[0];
      m.v = uv[1];
      m.color = with_alpha(c.has_color ? c.color : Color{0.43f, 0.66f, 0.86f, 1}, c.opacity.value_or(0.3));
      m.lit = false;
      m.outline = c.outline;
      panel.surfaces.push_back(m);
    } else {
      Common dc = c;
      if (!item["dashed"]) dc.dashed = true;  // construction lines
      LineMark l = line({o, o + uv[0], o + uv[0] + uv[1], o + uv[1]}, dc, s);
      l.closed = true;
      panel.lines.push_back(l);
    }
  } else if (kind == "parallelepiped") {
    keys({});
    r.check_keys(spec, {"span"}, "parallelepiped");
    const auto e = vectors_of(r, spec["span"] ? spec["span"] : spec, 3, "parallelepiped");
    Common dc = c;
    if (!item["dashed"]) dc.dashed = true;
    for (int i = 0; i < 3; ++i) {
      const Vec3& u = e[size_t(i)];
      const Vec3& v = e[size_t((i + 1) % 3)];
      const Vec3& w = e[size_t((i + 2) % 3)];
      for (const Vec3& base : {Vec3(at), Vec3(at + v), Vec3(at + w), Vec3(at + v + w)}) {
        LineMark l = line({base, base + u}, dc, s);
        l.label.reset();
        panel.lines.push_back(l);
      }
    }
  } else if (kind == "right_angle") {
    keys({"size"});
    r.check_keys(spec, {"between", "size"}, "right_angle");
    const auto uv = vectors_of(r, spec["between"] ? spec["between"] : spec, 2, "right_angle");
    const double size = spec["size"] ? r.number(spec["size"]) : 0.12;
    if (uv[0].norm() < 1e-12 || uv[1].norm() < 1e-12) r.fail(spec, "a right angle needs two non-zero vectors");
    const Vec3 a = size * uv[0].normalized(), b = size * uv[1].normalized();
    Common rc = c;
    if (!c.width) rc.width = 0.6f;
    panel.lines.push_back(line({at + a, at + a + b, at + b}, rc, s));
  } else if (kind == "arc") {
    keys({"arrow"});
    r.check_keys(spec, {"center", "axis", "from", "angle", "radius"}, "arc");
    if (!spec["axis"] || !spec["from"] || !spec["angle"]) r.fail(spec, "an arc needs an axis, a from direction and an angle");
    const Vec3 center = spec["center"] ? r.vector(spec["center"]) : Vec3(Vec3::Zero());
    auto axis = g::unit_axis(r.vector(spec["axis"]));
    if (!axis) r.fail(spec["axis"], axis.error().message);
    Vec3 from = r.vector(spec["from"]);
    from -= from.dot(*axis) * *axis;
    if (from.norm() < 1e-12) r.fail(spec["from"], "the arc's from direction is along its axis");
    const double radius = spec["radius"] ? r.number(spec["radius"]) : from.norm();
    const double angle = r.number(spec["angle"]);
    std::vector<Vec3> pts;
    for (int i = 0; i <= 64; ++i) {
      pts.push_back(center + g::rotation_from_angle_axis({angle * i / 64, *axis}) * (radius * from.normalized()));
    }
    const bool with_arrow = !item["arrow"] || r.boolean(item["arrow"]);
    if (with_arrow) {
      // an arrowhead at the end, along the arc's tangent (its shaft hides under the arc)
      const Vec3 end = pts.back();
      const Vec3 tangent = (angle >= 0 ? 1.0 : -1.0) * axis->cross(end - center).normalized();
      ArrowMark a = arrow(end - tangent * (0.3 * radius * std::min(std::abs(angle), 1.0)), end, c, s, std::nullopt);
      a.dash.clear();
      panel.arrows.push_back(a);
    }
    LineMark l = line(pts, c, s);
    l.label = c.label;
    panel.lines.push_back(l);
  } else if (kind == "sphere") {
    keys({});
    r.check_keys(spec, {"center", "radius"}, "sphere");
    SurfaceMark m;
    m.shape = Shape::sphere;
    m.center = spec["center"] ? r.vector(spec["center"]) : Vec3(Vec3::Zero());
    m.radius = spec["radius"] ? r.number(spec["radius"]) : 1.0;
    if (m.radius <= 0) r.fail(spec["radius"], "the radius is not positive");
    m.axis = Vec3::Zero();  // the whole sphere
    m.color = with_alpha(c.has_color ? c.color : Color{0.62f, 0.79f, 0.88f, 1}, c.opacity.value_or(1.0));
    m.outline = item["outline"] ? c.outline : false;
    panel.surfaces.push_back(m);
  } else if (kind == "disc") {
    keys({});
    r.check_keys(spec, {"center", "normal", "radius"}, "disc");
    SurfaceMark m;
    m.shape = Shape::disc;
    m.center = spec["center"] ? r.vector(spec["center"]) : Vec3(Vec3::Zero());
    m.axis = spec["normal"] ? r.vector(spec["normal"]) : Vec3(Vec3::UnitZ());
    if (m.axis.norm() < 1e-12) r.fail(spec["normal"], "the normal is the zero vector");
    m.radius = spec["radius"] ? r.number(spec["radius"]) : 1.0;
    m.color = with_alpha(c.has_color ? c.color : Color{0.62f, 0.79f, 0.88f, 1}, c.opacity.value_or(0.3));
    m.lit = false;
    m.outline = c.outline;
    panel.surfaces.push_back(m);
  } else if (kind == "label") {
    keys({});
    panel.texts.push_back(text_mark(at, r.label(spec, c.placement), c.color));
  } else if (kind == "basis") {
    keys({"span"});
    const Record& b = record_of(r, spec, {"basis", "dual basis", "frame"});
    const int dim = int(std::get<double>(*b.field("dimension")));
    const Vec3 o = b.kind == "frame" && !item["at"] ? std::get<Vec3>(*b.field("origin")) : at;
    if (!c.labels.empty() && int(c.labels.size()) != dim) r.fail(item["labels"], "give one label per basis vector");
    std::vector<Vec3> vs;
    for (int i = 0; i < dim; ++i) {
      vs.push_back(std::get<Vec3>(*b.field("b" + std::to_string(i + 1))));
      std::optional<LabelSpec> l;
      if (!c.labels.empty()) l = c.labels[size_t(i)];
      panel.arrows.push_back(arrow(o, o + vs.back(), c, s, l));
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
  } else if (kind == "frame") {
    keys({"origin_label"});
    const Record& f = record_of(r, spec, {"frame"});
    const int dim = int(std::get<double>(*f.field("dimension")));
    const Vec3 o = std::get<Vec3>(*f.field("origin"));
    for (int i = 0; i < dim; ++i) {
      std::optional<LabelSpec> l;
      if (!c.labels.empty() && size_t(i) < c.labels.size()) l = c.labels[size_t(i)];
      panel.arrows.push_back(arrow(o, o + std::get<Vec3>(*f.field("b" + std::to_string(i + 1))), c, s, l));
    }
    PointMark p;
    p.at = o;
    p.color = c.color;
    p.radius_pt = 2.2f;
    if (item["origin_label"]) p.label = r.label(item["origin_label"], Placement::below_left);
    panel.points.push_back(p);
  } else if (kind == "axis_of_motion") {
    keys({});
    axis_of_motion(r, spec, c, s, panel);
  } else if (kind == "rotation_space") {
    keys({});
    rotation_space(r, spec, c, s, panel);
  } else if (kind == "mesh") {
    keys({});
    r.check_keys(spec, {"file", "motion", "scale"}, "mesh");
    if (!spec["file"]) r.fail(spec, "a mesh needs its file");
    MeshMark m;
    const std::filesystem::path base = std::filesystem::path(r.file()).parent_path();
    const std::filesystem::path file = base / r.word(spec["file"]);
    std::error_code ec;
    if (!std::filesystem::is_regular_file(file, ec)) r.fail(spec["file"], "mesh file " + file.string() + " does not exist");
    m.file = file.string();
    m.at = r.at(spec["file"]);
    if (spec["motion"]) {
      const Record& mo = record_of(r, spec["motion"], {"motion"});
      m.R = std::get<Mat3>(*mo.field("R"));
      m.t = std::get<Vec3>(*mo.field("o_prime"));
    }
    m.scale = spec["scale"] ? r.number(spec["scale"]) : 1.0;
    m.color = c.has_color ? c.color : Color{0.78f, 0.74f, 0.68f, 1};
    m.outline = c.outline;
    panel.meshes.push_back(m);
    figure.loaded_files.push_back(m.file);
  } else if (kind == "free_vector") {
    // A free vector (§ 3.3): the class of all its translates, drawn bound at several anchors.
    keys({"anchors"});
    const Vec3 v = r.vector(spec);
    if (!item["anchors"] || !item["anchors"].IsSequence() || item["anchors"].size() == 0) {
      r.fail(item, "a free vector needs its anchors, the points it is drawn from");
    }
    bool first = true;
    for (const auto& a : item["anchors"]) {
      const Vec3 p = r.vector(a);
      panel.arrows.push_back(arrow(p, p + v, c, s, first ? c.label : std::nullopt));
      first = false;
    }
  } else if (kind == "ruler") {
    // A marked ruler (§ 3.1, Fig. 3.1): a bar from its origin to its mark, the mark an arrow.
    keys({});
    r.check_keys(spec, {"from", "to"}, "ruler");
    if (!spec["from"] || !spec["to"]) r.fail(spec, "a ruler needs from and to (its origin and its mark)");
    const Vec3 a = r.vector(spec["from"]), b = r.vector(spec["to"]);
    Common bar = c;
    bar.color = c.has_color ? with_alpha(c.color, 0.35) : Color{0.55f, 0.45f, 0.3f, 0.35f};
    bar.width = c.width.value_or(7.0f);
    LineMark band = line({a, b}, bar, s);
    band.label.reset();
    panel.lines.push_back(band);
    Common mark = c;
    mark.width = 1.0f;
    panel.arrows.push_back(arrow(a, b, mark, s, c.label));
  } else if (kind == "trail") {
    // The path of a point through the frames so far, broken where it jumps
    // (across the identified boundary of a rotation-space diagram, say).
    keys({"jump"});
    r.check_keys(spec, {"point"}, "trail");
    if (!spec["point"]) r.fail(spec, "a trail needs the point it follows");
    const double jump = item["jump"] ? r.number(item["jump"]) : 1.0;
    std::vector<Vec3> pts = r.trail ? r.trail(spec["point"]) : std::vector<Vec3>{};
    if (pts.empty()) pts.push_back(r.vector(spec["point"]));
    std::vector<Vec3> piece{pts.front()};
    auto flush = [&] {
      if (piece.size() >= 2) {
        LineMark l = line(piece, c, s);
        l.label.reset();
        panel.lines.push_back(l);
      }
    };
    for (size_t i = 1; i < pts.size(); ++i) {
      if ((pts[i] - pts[i - 1]).norm() > jump) {
        flush();
        piece.clear();
      }
      piece.push_back(pts[i]);
    }
    flush();
    PointMark head;
    head.at = pts.back();
    head.color = c.color;
    head.radius_pt = c.radius_pt.value_or(2.4f);
    head.label = c.label;
    panel.points.push_back(head);
  } else if (kind == "csv_points") {
    keys({"antipodes", "line_color"});
    r.check_keys(spec, {"file"}, "csv_points");
    const std::filesystem::path file = std::filesystem::path(r.file()).parent_path() / r.word(spec["file"]);
    std::ifstream in(file);
    if (!in) r.fail(spec["file"], "cannot read " + file.string());
    figure.loaded_files.push_back(file.string());
    std::string header;
    std::getline(in, header);
    std::vector<std::string> cols;
    {
      std::stringstream hs(header);
      std::string col;
      while (std::getline(hs, col, ',')) cols.push_back(col);
    }
    auto index = [&](const char* name) {
      for (size_t i = 0; i < cols.size(); ++i) {
        if (cols[i] == name) return int(i);
      }
      r.fail(spec["file"], std::string("the CSV file has no column ") + name);
    };
    const int px = index("px"), py = index("py"), pz = index("pz");
    int cr = -1, cg = -1, cb = -1;
    if (std::find(cols.begin(), cols.end(), "r") != cols.end()) { cr = index("r"); cg = index("g"); cb = index("b"); }
    const int antipodes = item["antipodes"] ? int(r.number(item["antipodes"])) : 0;
    const Color line_color = item["line_color"] ? r.color(item["line_color"]) : Color{0.33f, 0.33f, 0.33f, 1};
    std::string row;
    for (int k = 0; std::getline(in, row); ++k) {
      std::vector<double> v;
      std::stringstream rs(row);
      std::string cell;
      while (std::getline(rs, cell, ',')) v.push_back(std::strtod(cell.c_str(), nullptr));
      if (v.size() < cols.size()) r.fail(spec["file"], file.string() + " row " + std::to_string(k + 2) + " is short");
      PointMark p;
      p.at = Vec3(v[size_t(px)], v[size_t(py)], v[size_t(pz)]);
      p.color = cr >= 0 ? Color{float(v[size_t(cr)]), float(v[size_t(cg)]), float(v[size_t(cb)]), 1} : c.color;
      p.radius_pt = c.radius_pt.value_or(1.2f);
      p.hidden = Hidden::faded;
      panel.points.push_back(p);
      if (k < antipodes) {
        PointMark q = p;
        q.at = -p.at;
        panel.points.push_back(q);
        Common lc = c;
        lc.color = line_color;
        lc.width = c.width.value_or(0.25f);
        LineMark l = line({p.at, -p.at}, lc, s);
        l.label.reset();
        panel.lines.push_back(l);
      }
    }
  } else {
    const std::string guess = closest(kind, item_kinds());
    r.fail(kind_node, "unknown item '" + kind + "'" + (guess.empty() ? "" : "; did you mean '" + guess + "'?"));
  }
}

}  // namespace

}  // namespace geofig::scene
