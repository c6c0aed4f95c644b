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
    panel.lines.push_back(l);
  }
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
  m.color = c.has_color ? c.color : Color{0.78f, 0.74f, 0.68f, 1};
  m.outline = c.outline;
  panel.meshes.push_back(m);
  figure.loaded_files.push_back(m.file);
}

}  // namespace

std::vector<ItemKind> surface_kinds() {
  return {
      {"plane", {"centered"}, build_plane},
      {"parallelogram", {"centered"}, build_plane},
      {"parallelepiped", {}, build_parallelepiped},
      {"sphere", {}, build_sphere},
      {"disc", {}, build_disc},
      {"mesh", {}, build_mesh},
  };
}

}  // namespace geofig::scene
