// Meshes from files (OBJ, STL, PLY, glTF…) through assimp, as DrawList meshes.
#pragma once

#include <string>

#include "draw/primitives.h"

namespace geofig::figure {

// Loads every mesh of the file, merged, with the file's normals (flat shading
// when it has none). assimp reads it in a child process with a memory and a
// time limit, so a file that crashes or exhausts assimp is an error. Throws
// std::runtime_error saying why (missing, unreadable, empty, over the limits of
// base/limits.h: its file size before reading, its triangles after).
draw::Mesh load_mesh_file(const std::string& path);

}  // namespace geofig::figure
