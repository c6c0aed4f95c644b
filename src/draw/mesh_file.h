// Meshes from files (OBJ, STL, PLY, glTF…) through assimp, as DrawList meshes.
#pragma once

#include <string>

#include "draw/primitives.h"

namespace geofig::draw {

// Limits on what a figure loads, so a wrong file cannot exhaust memory.
inline constexpr size_t kMaxMeshTriangles = 2'000'000;

// Loads every mesh of the file, merged, with the file's normals (flat shading
// when it has none). Throws
// std::runtime_error saying why (missing, unreadable, empty, too large).
Mesh load_mesh_file(const std::string& path);

}  // namespace geofig::draw
