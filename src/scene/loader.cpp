#include "scene/loader.h"

#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>

#include "scene/items.h"
#include "scene/objects.h"

namespace geofig::scene {

namespace {

void read_figure(Reader& r, const YAML::Node& n, Figure& f) {
  r.check_keys(n, {"size", "dpi", "style"}, "figure");
  if (n["dpi"]) {
    f.dpi = r.number(n["dpi"]);
    if (!(f.dpi >= 10 && f.dpi <= 4800)) r.fail(n["dpi"], "dpi must be between 10 and 4800");
  }
  if (const YAML::Node size = n["size"]) {
    if (!size.IsSequence() || size.size() != 2) r.fail(size, "size is [width, height] in pixels, or [\"12 cm\", \"9 cm\"]");
    int px[2];
    for (int i = 0; i < 2; ++i) {
      const YAML::Node e = size[size_t(i)];
      std::string w = e.IsScalar() ? e.Scalar() : "";
      double v;
      if (w.size() > 2 && (w.substr(w.size() - 2) == "cm" || w.substr(w.size() - 2) == "mm")) {
        const double unit = w.substr(w.size() - 2) == "cm" ? 1.0 / 2.54 : 1.0 / 25.4;
        Position p = r.at(e);
        const Value len = evaluate(w.substr(0, w.size() - 2), r.env(), p);
        if (!std::holds_alternative<double>(len)) r.fail(e, "a length is a number of cm or mm");
        v = std::get<double>(len) * unit * f.dpi;
      } else {
        v = r.number(e);
      }
      if (!(v >= 1) || v > kMaxImageSide) {
        r.fail(e, "image size " + std::to_string(long(v)) + " px is beyond the limit (1 to " +
                      std::to_string(kMaxImageSide) + " px, llvmpipe's largest target)");
      }
      px[i] = int(std::lround(v));
    }
    f.width_px = px[0];
    f.height_px = px[1];
  }
  if (const YAML::Node st = n["style"]) {
    if (st.IsScalar()) {
      if (r.word(st) != "lecture") r.fail(st, "the only style is lecture; override its values with a map");
    } else {
      r.check_keys(st, {"label", "halo", "stroke", "arrow", "head_length", "head_width"}, "style");
      if (st["label"]) f.style.label_pt = r.number(st["label"]);
      if (st["halo"]) f.style.halo_pt = r.number(st["halo"]);
      if (st["stroke"]) f.style.stroke_pt = r.number(st["stroke"]);
      if (st["arrow"]) f.style.arrow_pt = r.number(st["arrow"]);
      if (st["head_length"]) f.style.head_length_pt = r.number(st["head_length"]);
      if (st["head_width"]) f.style.head_width_pt = r.number(st["head_width"]);
    }
  }
}

CameraSpec read_camera(Reader& r, const YAML::Node& n) {
  r.check_keys(n, {"eye", "target", "up", "fov", "elevation", "azimuth", "distance", "projection", "height"}, "camera");
  CameraSpec c;
  if (n["projection"]) {
    const std::string p = r.word(n["projection"]);
    if (p == "orthographic") {
      c.projection = ProjectionKind::orthographic;
      c.eye = Vec3(0, 0, 10);
      c.up = Vec3(0, 1, 0);
    } else if (p != "perspective") {
      r.fail(n["projection"], "projection is perspective or orthographic");
    }
  }
  if (n["target"]) c.target = r.vector(n["target"]);
  if (c.projection == ProjectionKind::orthographic && !n["eye"]) c.eye = c.target + Vec3(0, 0, 10);
  if (n["elevation"] || n["azimuth"] || n["distance"]) {
    // WORKLOADS.md's convention: the eye at T + d (cos e cos a, cos e sin a, sin e), degrees.
    const double e = (n["elevation"] ? r.number(n["elevation"]) : 20) * std::numbers::pi / 180;
    const double a = (n["azimuth"] ? r.number(n["azimuth"]) : -50) * std::numbers::pi / 180;
    const double d = n["distance"] ? r.number(n["distance"]) : 7;
    c.eye = c.target + d * Vec3(std::cos(e) * std::cos(a), std::cos(e) * std::sin(a), std::sin(e));
  }
  if (n["eye"]) c.eye = r.vector(n["eye"]);
  if (n["up"]) c.up = r.vector(n["up"]);
  if (n["fov"]) c.fov_deg = r.number(n["fov"]);
  if (n["height"]) c.height = r.number(n["height"]);
  if ((c.eye - c.target).norm() < 1e-9) r.fail(n, "the camera's eye is at its target");
  if ((c.eye - c.target).cross(c.up).norm() < 1e-9) r.fail(n, "the camera's up is along its view direction");
  if (!(c.fov_deg > 1 && c.fov_deg < 170)) r.fail(n["fov"], "fov is between 1 and 170 degrees");
  return c;
}

void read_draw(Reader& r, const YAML::Node& list, const StyleSpec& style, PanelSpec& panel, Figure& f) {
  if (!list.IsSequence()) r.fail(list, "draw is a list of items");
  for (const auto& item : list) add_item(r, item, style, panel, f);
}

Figure load(const YAML::Node& doc, const std::string& path, const std::map<std::string, double>& overrides) {
  Environment env;
  Reader r(path, env);
  Figure f;
  f.file = path;
  if (!doc.IsMap()) throw SceneError(Position{path, 1, 1}, "a scene is a map with figure, camera, let and draw");
  r.check_keys(doc, {"figure", "camera", "params", "let", "draw", "panels", "animate"}, "the scene");
  if (doc["figure"]) read_figure(r, doc["figure"], f);
  if (const YAML::Node p = doc["params"]) {
    if (!p.IsMap()) r.fail(p, "params is a map of names to numbers");
    for (const auto& kv : p) env.params[kv.first.Scalar()] = r.number(kv.second);
  }
  for (const auto& [k, v] : overrides) env.params[k] = v;
  if (const YAML::Node let = doc["let"]) {
    if (!let.IsMap()) r.fail(let, "let is a map of names to objects");
    for (const auto& kv : let) {
      const std::string name = kv.first.Scalar();
      define_object(r, name, kv.second);
      if (auto it = env.objects.find(name); it != env.objects.end()) f.objects.emplace_back(name, it->second);
    }
  }
  const CameraSpec camera = doc["camera"] ? read_camera(r, doc["camera"]) : CameraSpec{};
  if (doc["panels"]) {
    if (doc["draw"]) r.fail(doc["draw"], "a scene has either draw (one panel) or panels, not both");
    const YAML::Node panels = doc["panels"];
    if (!panels.IsSequence() || panels.size() == 0) r.fail(panels, "panels is a list of {camera, draw}");
    for (const auto& p : panels) {
      r.check_keys(p, {"camera", "draw", "tag"}, "a panel");
      PanelSpec spec;
      spec.camera = p["camera"] ? read_camera(r, p["camera"]) : camera;
      if (p["tag"]) spec.tag = r.word(p["tag"]);
      if (p["draw"]) read_draw(r, p["draw"], f.style, spec, f);
      f.panels.push_back(std::move(spec));
    }
  } else {
    PanelSpec spec;
    spec.camera = camera;
    if (doc["draw"]) read_draw(r, doc["draw"], f.style, spec, f);
    f.panels.push_back(std::move(spec));
  }
  return f;
}

}  // namespace

Figure load_scene_text(const std::string& text, const std::string& path, const std::map<std::string, double>& params) {
  YAML::Node doc;
  try {
    doc = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw SceneError(Position{path, e.mark.line + 1, e.mark.column + 1}, "not valid YAML: " + e.msg);
  }
  return load(doc, path, params);
}

Figure load_scene(const std::string& path, const std::map<std::string, double>& params) {
  std::ifstream in(path);
  if (!in) throw SceneError(Position{path, 0, 0}, "cannot read the scene file");
  std::stringstream ss;
  ss << in.rdbuf();
  return load_scene_text(ss.str(), path, params);
}

}  // namespace geofig::scene
