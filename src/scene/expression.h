// Expressions in scene files: numbers such as `pi/3`, `2*cos(t)`, `30 deg`;
// vectors `[1, 0, 2]`, `beta.b1 + 0.5*beta.b2`, `cross(u, v)`; names of
// parameters and of objects, their fields by path. Errors name the column.
#pragma once

#include <map>
#include <string>

#include "scene/diagnostic.h"
#include "scene/value.h"

namespace geofig::scene {

struct Environment {
  std::map<std::string, double> params;
  std::map<std::string, Record> objects;
};

// Evaluates `text`, which stands at `at` in the scene file (errors are
// reported at the column inside it). Throws SceneError.
Value evaluate(const std::string& text, const Environment& env, const Position& at);

}  // namespace geofig::scene
