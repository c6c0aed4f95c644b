// The named objects of `let:`, computed by the geometry core: bases and dual
// bases, points, vectors, affine frames, rotations in every representation,
// motions, axes of motion, moved points, coordinates, the Rodrigues
// construction, the solution space of a linear system.
#pragma once

#include <string>

#include "scene/yaml_access.h"

namespace geofig::scene {

// Evaluates one definition and adds it to the environment (a number becomes
// a parameter, anything else a record). Throws SceneError.
void define_object(Reader& r, const std::string& name, const YAML::Node& spec);

// `f(t, u): EXPR` in `let:`: the function f of the parameters t and u, whose
// value is EXPR, callable in every later expression. `key` is the
// signature, `body` the expression. Throws SceneError.
void define_function(Reader& r, const YAML::Node& key, const YAML::Node& body);

// The record of an object written inline, `kind: args` (a basis or frame in
// the item that draws it). Throws SceneError.
Record object_record(Reader& r, const std::string& kind, const YAML::Node& args);

// The names of the object kinds, for messages and the language reference.
const std::vector<std::string>& object_kinds();

}  // namespace geofig::scene
