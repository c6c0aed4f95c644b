// The lecture style (styles/lecture.yaml, embedded at build time): the sizes
// every figure starts from and the palette of named colours.
#pragma once

#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "scene/figure.h"

namespace geofig::scene {

struct LectureStyle {
  StyleSpec sizes;
  std::vector<std::pair<std::string, Color>> palette;
};

const LectureStyle& lecture_style();

// A colour of the palette by its name, for the colours items default to: a
// name the palette lacks is a bug (std::logic_error), not bad input.
Color palette_color(std::string_view name);

// The themes by the words a style names them with (style: {theme: dark}).
const std::vector<std::pair<std::string, Theme>>& theme_names();

// The embedded text of styles/lecture.yaml.
extern const char* const kLectureStyleYaml;

}  // namespace geofig::scene
