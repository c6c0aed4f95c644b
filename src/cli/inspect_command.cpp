#include <cstdio>
#include <string>

#include "cli/commands.h"
#include "cli/json_text.h"
#include "cli/options.h"
#include "cli/scene_render.h"
#include "scene/loader.h"

namespace geofig::cli {

namespace {

// A list of as many numbers as the vector has: 2 of the plane, 3 of space, 4 of a quaternion.
template <class Vector>
std::string json_list(const Vector& x) {
  std::string s = "[";
  for (Eigen::Index k = 0; k < x.size(); ++k) s += (k ? ", " : "") + json_number(x(k));
  return s + "]";
}

// A matrix as its rows, 2x2 of the plane or 3x3 of space.
template <class Matrix>
std::string json_rows(const Matrix& m) {
  std::string s = "[";
  for (Eigen::Index i = 0; i < m.rows(); ++i) s += (i ? ", " : "") + json_list(m.row(i));
  return s + "]";
}

std::string json(const scene::Value& v) {
  if (auto* d = std::get_if<double>(&v)) return json_number(*d);
  if (auto* x = std::get_if<scene::Vec3>(&v)) return json_list(*x);
  if (auto* x2 = std::get_if<scene::Vec2>(&v)) return json_list(*x2);
  if (auto* m = std::get_if<scene::Mat3>(&v)) return json_rows(*m);
  if (auto* m2 = std::get_if<scene::Mat2>(&v)) return json_rows(*m2);
  if (auto* q = std::get_if<scene::Quaternion>(&v)) return json_list(*q);
  if (auto* m = std::get_if<scene::Motion>(&v)) return "{\"R\": " + json_rows(m->R) + ", \"o_prime\": " + json_list(m->o_prime) + "}";
  if (auto* p = std::get_if<scene::PlaneMotion>(&v)) return "{\"R\": " + json_rows(p->R) + ", \"o_prime\": " + json_list(p->o_prime) + "}";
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
