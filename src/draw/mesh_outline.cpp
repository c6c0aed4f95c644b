#include "draw/mesh_outline.h"

#include <algorithm>
#include <array>
#include <climits>
#include <cmath>
#include <cstdint>
#include <map>
#include <unordered_map>

namespace geofig::draw {



namespace {

// Welds vertices that share a position (seams of spheres and cylinders), so
// seams are not mistaken for boundaries.
std::vector<uint32_t> weld(const std::vector<Vec3>& positions, double scale) {
  std::map<std::array<long long, 3>, uint32_t> seen;
  std::vector<uint32_t> id(positions.size());
  const double q = 1e6 / std::max(scale, 1e-12);
  for (size_t i = 0; i < positions.size(); ++i) {
    const auto& p = positions[i];
    const std::array<long long, 3> key{std::llround(p.x() * q), std::llround(p.y() * q), std::llround(p.z() * q)};
    id[i] = seen.emplace(key, uint32_t(seen.size())).first->second;
  }
  return id;
}

}  // namespace

std::vector<std::vector<Vec3>> mesh_outline(const Mesh& mesh, const Camera& camera) {
  const auto& P = mesh.positions;
  double scale = 0;
  for (const auto& p : P) scale = std::max(scale, p.cwiseAbs().maxCoeff());
  const std::vector<uint32_t> id = weld(P, scale);
  std::vector<Vec3> welded_pos(P.size());
  for (size_t i = 0; i < P.size(); ++i) welded_pos[id[i]] = P[i];

  // Each undirected edge: the facing signs of the (up to two) triangles on it.
  struct EdgeFaces { int count = 0; int front = 0; Vec3 n0, n1; };
  std::unordered_map<uint64_t, EdgeFaces> edges;
  const Vec3 view_dir = (camera.target - camera.eye).normalized();
  for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    const uint32_t a = id[mesh.indices[t]], b = id[mesh.indices[t + 1]], c = id[mesh.indices[t + 2]];
    if (a == b || b == c || a == c) continue;  // degenerate after welding (a pole)
    const Vec3& pa = welded_pos[a];
    const Vec3 n = (welded_pos[b] - pa).cross(welded_pos[c] - pa);
    const Vec3 to_face = camera.projection == Projection::perspective ? Vec3(pa - camera.eye) : view_dir;
    const bool front = n.dot(to_face) < 0;
    for (auto [u, v] : {std::pair{a, b}, std::pair{b, c}, std::pair{c, a}}) {
      const uint64_t key = uint64_t(std::min(u, v)) << 32 | std::max(u, v);
      auto& e = edges[key];
      (e.count == 0 ? e.n0 : e.n1) = n.normalized();
      e.count++;
      e.front += front ? 1 : 0;
    }
  }
  // Keep boundary edges and edges between a front and a back face.
  std::unordered_map<uint32_t, std::vector<uint32_t>> adj;
  std::vector<std::pair<uint32_t, uint32_t>> kept;
  for (const auto& [key, e] : edges) {
    const bool boundary = e.count == 1;
    const bool silhouette = e.count == 2 && e.front == 1;
    // A crease: the surface folds by more than 40 degrees (a cylinder's rim).
    const bool crease = e.count == 2 && e.n0.dot(e.n1) < std::cos(40.0 * 3.14159265358979 / 180.0);
    if (!boundary && !silhouette && !crease) continue;
    const uint32_t u = uint32_t(key >> 32), v = uint32_t(key & 0xffffffffu);
    kept.emplace_back(u, v);
  }
  std::sort(kept.begin(), kept.end());  // deterministic chains, whatever the hash order
  for (auto [u, v] : kept) {
    adj[u].push_back(v);
    adj[v].push_back(u);
  }
  // Chain edges into polylines.
  std::map<std::pair<uint32_t, uint32_t>, bool> used;
  auto take = [&](uint32_t u, uint32_t v) {
    auto k = std::pair{std::min(u, v), std::max(u, v)};
    if (used[k]) return false;
    used[k] = true;
    return true;
  };
  std::vector<std::vector<Vec3>> out;
  for (auto [u0, v0] : kept) {
    if (!take(u0, v0)) continue;
    std::vector<uint32_t> chain{u0, v0};
    for (bool forward : {true, false}) {
      for (;;) {
        const uint32_t end = forward ? chain.back() : chain.front();
        uint32_t next = UINT32_MAX;
        for (uint32_t w : adj[end]) {
          if (take(end, w)) { next = w; break; }
        }
        if (next == UINT32_MAX) break;
        if (forward) chain.push_back(next);
        else chain.insert(chain.begin(), next);
      }
    }
    std::vector<Vec3> pts;
    for (uint32_t i : chain) pts.push_back(welded_pos[i]);
    out.push_back(std::move(pts));
  }
  return out;
}

}  // namespace geofig::draw
