// Expressions in scene files: numbers such as `pi/3`, `2*cos(t)`, `30 deg`;
// vectors `[1, 0, 2]`, `beta.b1 + 0.5*beta.b2`, `cross(u, v)`; names of
// parameters and of objects, their fields by path. Errors name the column.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "scene/diagnostic.h"
#include "scene/value.h"

namespace geofig::scene {

// A function of the scene's own, `f(t): 'cos(t) * ex + sin(t) * ey'` in
// `let:`: its parameters' names and the expression of its body, where it
// stands in the file. A call binds the parameters to the arguments' values,
// which may be numbers, vectors, matrices, motions or quaternions, and sees
// the names the scene had defined before the function, and its parameters.
struct UserFunction {
  std::vector<std::string> params;
  std::string body;
  Position at;
};

struct Environment {
  std::map<std::string, double> params;
  std::map<std::string, Record> objects;
  std::map<std::string, UserFunction> functions;
};

// Evaluates `text`, which stands at `at` in the scene file (errors are
// reported at the column inside it). Throws SceneError.
Value evaluate(const std::string& text, const Environment& env, const Position& at);

// The names of the functions the language has (sin, dot, rotation, ...).
const std::vector<std::string>& builtin_functions();

}  // namespace geofig::scene
