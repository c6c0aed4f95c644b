// Repetition in a draw list: an item `{for: {k: RANGE, ...}, draw: [...]}`
// draws its `draw:` once for every value of its variables (all combinations,
// the first variable outermost), with each variable a number that every
// expression, label (`'P_{= k}'`) and nested loop of the body can use.
// RANGE is a list of expressions, `range(n)`, `range(a, b)`, `range(a, b, step)`
// (b excluded, as in Python), or `linspace(a, b, n)` (both ends included).
// In `let:` written as a list, `{for: {k: range(5)}, let: {'P{= k}': ...}}`
// defines one object per value, named with the value (P0 … P4).
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "scene/yaml_access.h"

namespace geofig::scene {

// Whether `item` is a loop.
bool is_loop(const YAML::Node& item);

// The values of a loop variable's RANGE. Throws SceneError.
std::vector<double> loop_values(const Reader& r, const YAML::Node& range);

// Runs `body(loop[body_key])` once per combination of the loop's values, with
// the variables set in the reader's environment (and restored after). `depth`
// is how many loops enclose this one; `body_key` is "draw" in a draw list and
// "let" in a list of definitions. Throws SceneError.
void for_each_iteration(Reader& r, const YAML::Node& loop, int depth, const char* body_key,
                        const std::function<void(const YAML::Node& body)>& body);

}  // namespace geofig::scene
