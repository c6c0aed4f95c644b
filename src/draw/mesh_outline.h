// The outline of a mesh as line art sees it from a camera: its boundary
// edges (an open surface's rim), its silhouette edges (where the surface
// turns away from the eye) and its creases (where it folds sharply, like a
// cylinder's rim), joined into polylines.
#pragma once

#include <vector>

#include "draw/camera.h"
#include "draw/primitives.h"

namespace geofig::draw {

std::vector<std::vector<Vec3>> mesh_outline(const Mesh& mesh, const Camera& camera);

}  // namespace geofig::draw
