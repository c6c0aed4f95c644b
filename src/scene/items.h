// The `draw:` items of a scene. What an item may be is one table, by family
// (scene/item_kind.h): marks, surfaces, bases and frames, data, and the
// rotation families drawn as a whole; this reads the options every item shares,
// finds its kind there, checks its keys and builds its marks.
#pragma once

#include <vector>

#include "scene/figure.h"
#include "scene/yaml_access.h"

namespace geofig::scene {

// Adds the marks of one item to the panel. Throws SceneError.
void add_item(Reader& r, const YAML::Node& item, const StyleSpec& style, PanelSpec& panel, Figure& figure);

const std::vector<std::string>& item_kinds();

}  // namespace geofig::scene
