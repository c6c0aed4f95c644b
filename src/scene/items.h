// The `draw:` items of a scene: basic marks (vector, arrow, point, segment,
// polyline, line, plane, sphere, disc, parallelogram, parallelepiped,
// right_angle, arc, label, mesh, csv_points) and the first-class families
// drawn as a whole (basis, frame, axis_of_motion, rotation_space).
#pragma once

#include <vector>

#include "scene/figure.h"
#include "scene/yaml_access.h"

namespace geofig::scene {

// Adds the marks of one item to the panel. Throws SceneError.
void add_item(Reader& r, const YAML::Node& item, const StyleSpec& style, PanelSpec& panel, Figure& figure);

const std::vector<std::string>& item_kinds();

}  // namespace geofig::scene
