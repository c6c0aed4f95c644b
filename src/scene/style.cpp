#include "scene/style.h"

#include <yaml-cpp/yaml.h>

#include <stdexcept>

#include "base/hex_color.h"

namespace geofig::scene {

namespace {

Color hex(const std::string& s) {
  const auto c = base::parse_hex_color(s);
  if (!c) throw std::logic_error("styles/lecture.yaml: bad colour " + s);
  return Color{(*c)[0], (*c)[1], (*c)[2], (*c)[3]};
}

LectureStyle parse() {
  // The file ships with geofig and is checked by its tests: a mistake here is a bug, not bad input.
  const YAML::Node n = YAML::Load(kLectureStyleYaml);
  LectureStyle s;
  s.sizes.label_pt = n["label"].as<double>();
  s.sizes.halo_pt = n["halo"].as<double>();
  s.sizes.stroke_pt = n["stroke"].as<double>();
  s.sizes.arrow_pt = n["arrow"].as<double>();
  s.sizes.head_length_pt = n["head_length"].as<double>();
  s.sizes.head_width_pt = n["head_width"].as<double>();
  for (const auto& kv : n["palette"]) s.palette.emplace_back(kv.first.Scalar(), hex(kv.second.Scalar()));
  return s;
}

}  // namespace

const LectureStyle& lecture_style() {
  static const LectureStyle s = parse();
  return s;
}

const std::vector<std::pair<std::string, Theme>>& theme_names() {
  static const std::vector<std::pair<std::string, Theme>> names = {
      {"lecture", Theme::lecture}, {"dark", Theme::dark}, {"print", Theme::print}, {"colorblind", Theme::colorblind}};
  return names;
}

Color palette_color(std::string_view name) {
  for (const auto& [k, c] : lecture_style().palette) {
    if (k == name) return c;
  }
  throw std::logic_error("styles/lecture.yaml has no colour " + std::string(name));
}

}  // namespace geofig::scene
