// Colours as expressions, wherever a colour is taken: `hsv(h, s, v)`,
// `mix(c1, c2, t)` and `palette(k)`, their numbers expressions of the
// scene's names, so a loop can colour by its value:
// `color: 'hsv(k / 6, 0.8, 0.9)'`, `color: 'mix(blue, red, t)'`,
// `color: 'palette(k)'`. Internal to geofig::scene.
#pragma once

#include <functional>
#include <string>

#include "scene/expression.h"
#include "scene/figure.h"

namespace geofig::scene {

// The colour of a name (the figure style's own colours, then the lecture
// palette's) or #rrggbb[aa]; throws SceneError at `at`.
using NamedColor = std::function<Color(const std::string& word, const Position& at)>;

// The colour `text` (which contains a call) stands for; `at` is where the
// text's first character stands. Throws SceneError at the argument's column.
Color color_expression(const std::string& text, const Environment& env, const Position& at, const NamedColor& named);

}  // namespace geofig::scene
