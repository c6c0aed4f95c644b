// Surfaces: planes and parallelograms, parallelepipeds, spheres, discs, and meshes read
// from files.
#include "scene/item_kind.h"
#include "scene/style.h"

#include <filesystem>

#include "geometry/tolerance.h"

namespace geofig::scene {

namespace {

namespace g = geofig::geometry;
using namespace item_marks;

// Where a patch's label stands, by `label_at`: its centre (the default), or a
// point [s, t] of it in the coordinates of its span, o + s u + t v, s and t
// from 0 to 1: [0, 0] the corner at `at`, [1, 1] the one across.
Vec3 patch_label_anchor(const Reader& r, const Common& c, const Vec3& o, const Vec3& u, const Vec3& v) {
  if (!c.label_at || (c.label_at->IsScalar() && (c.label_at->Scalar() == "center" || c.label_at->Scalar() == "middle"))) {
    return o + 0.5 * (u + v);
  }
  const char* what = "label_at is center or a point [s, t] of the patch, o + s u + t v with s, t from 0 to 1 "
                     "(a corner: [0, 0], [1, 0], [0, 1], [1, 1])";
  const YAML::Node& n = *c.label_at;
  if (!n.IsSequence() || n.size() != 2) r.fail(n, what);
  const double st[2] = {r.number(n[0]), r.number(n[1])};
  for (int i = 0; i < 2; ++i) {
    if (!(st[i] >= 0 && st[i] <= 1)) r.fail(n[i], what);
  }
  return o + st[0] * u + st[1] * v;
}

// A surface's label in the surface's colour darkened to half: in the colour
// itself it would lie on the surface's own tint (orange on orange, about
// 1.7:1), too faint to read; the darker shade keeps it the surface's and
// legible (orange 4.5:1 and more). Uncoloured, it is the ink's black.
Color surface_label_color(const Common& c) {
  if (!c.has_color) return c.color;
  Color dark = c.color;
  dark.r *= 0.5f;
  dark.g *= 0.5f;
  dark.b *= 0.5f;
  return dark;
}

// Where a disc's label stands, by `label_at`: its centre (the default), or
// the point of its rim towards a direction d, d's part in the disc's plane
// (d less its part along the unit normal n, d - (d . n) n) scaled to the
// radius: no basis of the plane to choose, the reader's own directions.
Vec3 disc_label_anchor(const Reader& r, const Common& c, const Vec3& center, const Vec3& normal, double radius) {
  if (!c.label_at || (c.label_at->IsScalar() && (c.label_at->Scalar() == "center" || c.label_at->Scalar() == "middle"))) {
    return center;
  }
  const Vec3 n = normal.normalized();
  const Vec3 d = r.vector(*c.label_at);
  const Vec3 in_plane = d - d.dot(n) * n;
  if (in_plane.norm() < g::kZeroLength * std::max(1.0, d.norm())) {
    r.fail(*c.label_at, "label_at is center or a direction in the disc's plane, towards the point of its rim where "
                        "the label stands (this one is along the disc's normal, or zero)");
  }
  return center + radius * in_plane.normalized();
}

void build_plane(ItemContext& x) {
  [[maybe_unused]] auto& [r, item, spec, kind, c, s, panel, figure, at] = x;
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
    m.color = with_alpha(c.has_color ? c.color : palette_color("lightblue"), c.opacity.value_or(0.3));
    m.lit = false;
    m.outline = c.outline;
    panel.surfaces.push_back(m);
  } else {
    Common dc = c;
    if (!item["dashed"]) dc.dashed = true;  // construction lines
    LineMark l = line({o, o + uv[0], o + uv[0] + uv[1], o + uv[1]}, dc, s);
    l.closed = true;
    l.label.reset();  // a label of its own, where the plane's stands
    panel.lines.push_back(l);
  }
  if (c.label) panel.texts.push_back(text_mark(patch_label_anchor(r, c, o, uv[0], uv[1]), *c.label,
                                               kind == "plane" ? surface_label_color(c) : c.color));  // a parallelogram is lines only
}

void build_parallelepiped(ItemContext& x) {
  [[maybe_unused]] auto& [r, item, spec, kind, c, s, panel, figure, at] = x;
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
}

void build_sphere(ItemContext& x) {
  [[maybe_unused]] auto& [r, item, spec, kind, c, s, panel, figure, at] = x;
  r.check_keys(spec, {"center", "radius"}, "sphere");
  SurfaceMark m;
  m.shape = Shape::sphere;
  m.center = spec["center"] ? r.vector(spec["center"]) : Vec3(Vec3::Zero());
  m.radius = spec["radius"] ? r.number(spec["radius"]) : 1.0;
  if (m.radius <= 0) r.fail(spec["radius"], "the radius is not positive");
  m.color = with_alpha(c.has_color ? c.color : palette_color("sky"), c.opacity.value_or(1.0));
  m.outline = item["outline"] ? c.outline : false;
  panel.surfaces.push_back(m);
}

void build_disc(ItemContext& x) {
  [[maybe_unused]] auto& [r, item, spec, kind, c, s, panel, figure, at] = x;
  r.check_keys(spec, {"center", "normal", "radius"}, "disc");
  SurfaceMark m;
  m.shape = Shape::disc;
  m.center = spec["center"] ? r.vector(spec["center"]) : Vec3(Vec3::Zero());
  m.axis = spec["normal"] ? r.vector(spec["normal"]) : Vec3(Vec3::UnitZ());
  if (m.axis.norm() < g::kZeroLength) r.fail(spec["normal"], "the normal is the zero vector");
  m.radius = spec["radius"] ? r.number(spec["radius"]) : 1.0;
  m.color = with_alpha(c.has_color ? c.color : palette_color("sky"), c.opacity.value_or(0.3));
  m.lit = false;
  m.outline = c.outline;
  panel.surfaces.push_back(m);
  if (c.label) {
    panel.texts.push_back(text_mark(disc_label_anchor(r, c, m.center, m.axis, m.radius), *c.label, surface_label_color(c)));
  }
}

void build_mesh(ItemContext& x) {
  [[maybe_unused]] auto& [r, item, spec, kind, c, s, panel, figure, at] = x;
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
    const Motion mo = motion_of(r, spec["motion"]);
    m.R = mo.R;
    m.t = mo.o_prime;
  }
  m.scale = spec["scale"] ? r.number(spec["scale"]) : 1.0;
  // Opaque unless `opacity` is given, which add_item applies to every mesh an
  // item draws (a robot's too): glass, its faces peeled in depth order by the
  // renderer (a mesh need not be convex).
  m.color = c.has_color ? c.color : Color{0.78f, 0.74f, 0.68f, 1};
  m.outline = c.outline;
  panel.meshes.push_back(m);
  figure.loaded_files.push_back(m.file);
}

}  // namespace

std::vector<ItemKind> surface_kinds() {
  return {
      {"plane", {"centered", "label", "label_at"}, build_plane},
      {"parallelogram", {"centered", "label", "label_at"}, build_plane},
      {"parallelepiped", {}, build_parallelepiped},
      {"sphere", {}, build_sphere},
      {"disc", {"label", "label_at"}, build_disc},
      {"mesh", {}, build_mesh},
  };
}

}  // namespace geofig::scene
