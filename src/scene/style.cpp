#include "scene/style.h"

#include <yaml-cpp/yaml.h>

#include <stdexcept>

namespace geofig::scene {

namespace {

Color hex(const std::string& s) {
  if (s.size() != 7 || s[0] != '#') throw std::logic_error("styles/lecture.yaml: bad colour " + s);
  const unsigned v = unsigned(std::stoul(s.substr(1), nullptr, 16));
  return Color{float((v >> 16) & 255) / 255.0f, float((v >> 8) & 255) / 255.0f, float(v & 255) / 255.0f, 1.0f};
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

}  // namespace geofig::scene
