#include "draw/mesh_file.h"

#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <assimp/Importer.hpp>
#include <filesystem>
#include <stdexcept>

#include "limits/limits.h"

namespace geofig::draw {

Mesh load_mesh_file(const std::string& path) {
  // Before assimp reads it: assimp holds the whole file, and its parse, in memory.
  std::error_code ec;
  const auto bytes = std::filesystem::file_size(path, ec);
  if (ec) throw std::runtime_error("cannot read mesh " + path + ": " + ec.message());
  if (bytes > limits::kMaxMeshFileBytes) {
    throw std::runtime_error("mesh " + path + " is larger than the limit of " +
                             std::to_string(limits::kMaxMeshFileBytes >> 20) + " MiB");
  }
  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFile(
      path, aiProcess_Triangulate | aiProcess_JoinIdenticalVertices | aiProcess_PreTransformVertices |
                aiProcess_SortByPType);
  if (!scene || !scene->mRootNode) {
    throw std::runtime_error("cannot read mesh " + path + ": " + importer.GetErrorString());
  }
  Mesh out;
  size_t triangles = 0;
  for (unsigned i = 0; i < scene->mNumMeshes; ++i) {
    const aiMesh* m = scene->mMeshes[i];
    if (!(m->mPrimitiveTypes & aiPrimitiveType_TRIANGLE)) continue;
    triangles += m->mNumFaces;
    if (triangles > limits::kMaxMeshTriangles) {
      throw std::runtime_error("mesh " + path + " has more than the limit of " +
                               std::to_string(limits::kMaxMeshTriangles) + " triangles");
    }
    const uint32_t base = uint32_t(out.positions.size());
    for (unsigned v = 0; v < m->mNumVertices; ++v) {
      const aiVector3D& p = m->mVertices[v];
      out.positions.emplace_back(p.x, p.y, p.z);
      // A file's own normals are kept (smooth where its author made them
      // smooth); without them faces are shaded flat, so edges stay sharp.
      if (m->mNormals) out.normals.emplace_back(m->mNormals[v].x, m->mNormals[v].y, m->mNormals[v].z);
    }
    for (unsigned f = 0; f < m->mNumFaces; ++f) {
      if (m->mFaces[f].mNumIndices != 3) continue;
      for (int k = 0; k < 3; ++k) out.indices.push_back(base + m->mFaces[f].mIndices[k]);
    }
  }
  if (out.normals.size() != out.positions.size()) out.normals.clear();
  if (out.indices.empty()) throw std::runtime_error("mesh " + path + " has no triangles");
  for (const auto& p : out.positions) {
    if (!p.allFinite()) throw std::runtime_error("mesh " + path + " has a NaN or infinite vertex");
  }
  return out;
}

}  // namespace geofig::draw
