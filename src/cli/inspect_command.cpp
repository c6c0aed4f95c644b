#include <charconv>
#include <cstdio>
#include <string>

#include "cli/commands.h"
#include "cli/options.h"
#include "cli/scene_render.h"
#include "scene/loader.h"

namespace geofig::cli {

namespace {

// The shortest decimal that reads back to the same double (std::to_chars),
// so a number inspect prints is the core's number, not a rounding of it.
// Values are finite: the scene refuses infinities and NaNs before.
std::string number(double v) {
  char b[32];
  const auto r = std::to_chars(b, b + sizeof b, v);
  return std::string(b, r.ptr);
}

std::string json_string(const std::string& s) {
  std::string o = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') o += '\\';
    o += c;
  }
  return o + "\"";
}

std::string json(const scene::Value& v) {
  if (auto* d = std::get_if<double>(&v)) return number(*d);
  if (auto* x = std::get_if<scene::Vec3>(&v)) return "[" + number(x->x()) + ", " + number(x->y()) + ", " + number(x->z()) + "]";
  if (auto* m = std::get_if<scene::Mat3>(&v)) {
    std::string s = "[";
    for (int i = 0; i < 3; ++i) {
      s += i ? ", [" : "[";
      for (int j = 0; j < 3; ++j) s += (j ? ", " : "") + number((*m)(i, j));
      s += "]";
    }
    return s + "]";
  }
  if (auto* m = std::get_if<scene::Motion>(&v)) return "{\"R\": " + json(m->R) + ", \"o_prime\": " + json(m->o_prime) + "}";
  return json_string(std::get<std::string>(v));
}

}  // namespace

int inspect_command(const Args& args) {
  constexpr const char* kHelp =
      "usage: geofig inspect FILE\n\nPrints every named object of the scene (FILE, or - for standard input) as\n"
      "JSON: bases, dual bases, rotations (matrix, axis and angle, Euler vector, quaternion), motions,\n"
      "axes of motion…; the scene need not draw anything, so inspect can be used to compute\n";
  Options given;
  if (const auto r = parse_options("inspect", {}, args, kHelp, given); r != ParseResult::ok) return exit_status(r);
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
