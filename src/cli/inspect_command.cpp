#include <cstdio>
#include <string>

#include "cli/commands.h"
#include "cli/json_text.h"
#include "cli/options.h"
#include "cli/scene_render.h"
#include "scene/loader.h"

namespace geofig::cli {

namespace {

std::string json(const scene::Value& v) {
  if (auto* d = std::get_if<double>(&v)) return json_number(*d);
  if (auto* x = std::get_if<scene::Vec3>(&v)) return "[" + json_number(x->x()) + ", " + json_number(x->y()) + ", " + json_number(x->z()) + "]";
  if (auto* m = std::get_if<scene::Mat3>(&v)) {
    std::string s = "[";
    for (int i = 0; i < 3; ++i) {
      s += i ? ", [" : "[";
      for (int j = 0; j < 3; ++j) s += (j ? ", " : "") + json_number((*m)(i, j));
      s += "]";
    }
    return s + "]";
  }
  if (auto* q = std::get_if<scene::Quaternion>(&v)) {
    return "[" + json_number((*q)(0)) + ", " + json_number((*q)(1)) + ", " + json_number((*q)(2)) + ", " + json_number((*q)(3)) + "]";
  }
  if (auto* m = std::get_if<scene::Motion>(&v)) return "{\"R\": " + json(m->R) + ", \"o_prime\": " + json(m->o_prime) + "}";
  return json_string(std::get<std::string>(v));
}

}  // namespace

int inspect_command(const Args& args) {
  constexpr const char* kInspectHelp =
      "usage: geofig inspect FILE\n\nPrints every named object of the scene (FILE, or - for standard input) as\n"
      "JSON: bases, dual bases, rotations (matrix, axis and angle, Euler vector, quaternion), motions,\n"
      "axes of motion…; the scene need not draw anything, so inspect can be used to compute\n";
  Options given;
  if (const auto r = parse_options("inspect", {}, args, kInspectHelp, given); r != ParseResult::ok) return exit_status(r);
  if (given.operands.size() != 1) {
    report_error("inspect", "inspect takes one scene file (geofig inspect --help)");
    return 1;
  }
  const std::string file = given.operands[0] == kStandardInput ? kStandardInputName : given.operands[0];
  try {
    const scene::Figure f = scene::evaluate_scene_objects(read_scene(given.operands[0]));
    std::string out = "{\n  \"file\": " + json_string(file) + ",\n  \"objects\": {";
    bool first = true;
    for (const auto& [name, rec] : f.objects) {
      out += std::string(first ? "" : ",") + "\n    " + json_string(name) + ": {\"kind\": " + json_string(rec.kind);
      for (const auto& [k, v] : rec.fields) out += ", " + json_string(k) + ": " + json(v);
      out += "}";
      first = false;
    }
    out += "\n  }\n}\n";
    std::fputs(out.c_str(), stdout);
    return 0;
  } catch (const scene::SceneError& e) {
    std::fprintf(stderr, "%s\n", e.formatted().c_str());
    return 1;
  }
}

}  // namespace geofig::cli
