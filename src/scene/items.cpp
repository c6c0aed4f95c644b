#include "scene/items.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "base/limits.h"
#include "geometry/angle_axis.h"
#include "geometry/tolerance.h"
#include "scene/item_marks.h"

namespace geofig::scene {

namespace g = geofig::geometry;
using namespace item_marks;

const std::vector<std::string>& item_kinds() {
  static const std::vector<std::string> k = {
      "vector", "arrow", "point", "segment", "polyline", "line", "plane", "sphere", "disc", "parallelogram",
      "parallelepiped", "right_angle", "arc", "label", "basis", "frame", "axis_of_motion", "rotation_space",
      "mesh", "csv_points", "trail", "free_vector", "ruler"};
  return k;
}

namespace {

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

std::vector<Vec3> vectors_of(const Reader& r, const YAML::Node& n, size_t count, const char* what) {
  if (!n.IsSequence() || n.size() != count) r.fail(n, std::string(what) + " takes " + std::to_string(count) + " vectors");
  std::vector<Vec3> v;
  for (const auto& e : n) v.push_back(r.vector(e));
  return v;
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
  // An item that draws a named object (`basis: beta_star`) names its marks
  // after it, so a report can say "beta_star.b2 moved": each arrow or point by
  // the object's field it shows, else by the object and the mark's number.
  const YAML::Node spec = kind.empty() ? YAML::Node() : item[kind];
  const Record* object = nullptr;
  std::string object_name;
  if (spec && spec.IsScalar()) {
    object_name = spec.Scalar();
    if (auto it = r.env().objects.find(object_name); it != r.env().objects.end()) object = &it->second;
  }
  auto field_at = [&](const Vec3& v) -> std::string {
    for (const auto& [field, value] : object->fields) {
      if (const Vec3* f = std::get_if<Vec3>(&value); f && (*f - v).norm() <= 1e-12 * std::max(1.0, f->norm())) return field;
    }
    return "";
  };
  const size_t made = panel.arrows.size() - arrows + panel.points.size() - points + panel.lines.size() - lines +
                      panel.surfaces.size() - surfaces + panel.meshes.size() - meshes + panel.texts.size() - texts;
  auto tag = [&](auto& marks, size_t from, const char* what, auto shown) {
    for (size_t i = from; i < marks.size(); ++i) {
      marks[i].source = source;
      if (!object) continue;
      const std::string field = shown(marks[i]);
      marks[i].name = !field.empty() ? object_name + "." + field
                      : made == 1    ? object_name
                                     : object_name + "[" + what + " " + std::to_string(i - from + 1) + "]";
    }
  };
  const auto none = [](const auto&) { return std::string(); };
  tag(panel.arrows, arrows, "arrow", [&](const ArrowMark& a) {
    const std::string by_vector = field_at(a.to - a.from);
    return by_vector.empty() ? field_at(a.to) : by_vector;
  });
  tag(panel.points, points, "point", [&](const PointMark& m) { return field_at(m.at); });
  tag(panel.lines, lines, "line", none);
  tag(panel.surfaces, surfaces, "surface", none);
  tag(panel.meshes, meshes, "mesh", none);
  tag(panel.texts, texts, "text", none);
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
    if (d.norm() < g::kZeroLength) r.fail(spec["direction"], "the direction is the zero vector");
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
    if (uv[0].norm() < g::kZeroLength || uv[1].norm() < g::kZeroLength) r.fail(spec, "a right angle needs two non-zero vectors");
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
    if (from.norm() < g::kZeroLength) r.fail(spec["from"], "the arc's from direction is along its axis");
    const double radius = spec["radius"] ? r.number(spec["radius"]) : from.norm();
    const double angle = r.number(spec["angle"]);
    const auto arc = g::circle_arc(center, *axis, from, radius, angle);
    if (!arc) r.fail(spec, arc.error().message);
    const bool with_arrow = !item["arrow"] || r.boolean(item["arrow"]);
    if (with_arrow) {
      // an arrowhead at the end, along the arc's tangent (its shaft hides under the arc)
      const Vec3 end = g::point_on(*arc, angle);
      const Vec3 tangent = g::tangent_at(*arc, angle);
      ArrowMark a = arrow(end - tangent * (0.3 * radius * std::min(std::abs(angle), 1.0)), end, c, s, std::nullopt);
      a.dash.clear();
      panel.arrows.push_back(a);
    }
    LineMark l = line({}, c, s);
    l.arc = ArcPath{*arc, 64};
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
    if (m.axis.norm() < g::kZeroLength) r.fail(spec["normal"], "the normal is the zero vector");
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
    std::error_code size_error;
    if (std::filesystem::file_size(file, size_error) > base::kMaxCsvBytes && !size_error) {
      r.fail(spec["file"], file.string() + " is larger than the limit of " + std::to_string(base::kMaxCsvBytes >> 20) +
                               " MiB for a CSV file");
    }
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
    const int antipodes = item["antipodes"] ? r.whole(item["antipodes"], 0, int(base::kMaxCsvRows), "antipodes") : 0;
    const Color line_color = item["line_color"] ? r.color(item["line_color"]) : Color{0.33f, 0.33f, 0.33f, 1};
    std::string row;
    for (int k = 0; std::getline(in, row); ++k) {
      if (size_t(k) >= base::kMaxCsvRows) {
        r.fail(spec["file"], file.string() + " has more than the limit of " + std::to_string(base::kMaxCsvRows) + " rows");
      }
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
