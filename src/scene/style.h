// The lecture style (styles/lecture.yaml, embedded at build time): the sizes
// every figure starts from and the palette of named colours.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "scene/figure.h"

namespace geofig::scene {

struct LectureStyle {
  StyleSpec sizes;
  std::vector<std::pair<std::string, Color>> palette;
};

const LectureStyle& lecture_style();

// The embedded text of styles/lecture.yaml.
extern const char* const kLectureStyleYaml;

}  // namespace geofig::scene
