#include "render/mesh_lighting.h"

#include <algorithm>
#include <cmath>

namespace geofig::render {

using draw::Vec3;

MeshLights mesh_lights(const draw::Camera& camera) {
  const Vec3 back = (camera.eye - camera.target).normalized();
  const Vec3 right = camera.up.cross(back).normalized();
  const Vec3 up = back.cross(right);
  return {(back + 0.55 * up - 0.35 * right).normalized(), (back - 0.25 * up + 0.6 * right).normalized()};
}

draw::Rgba lit_color(const draw::Rgba& color, Vec3 n, const Vec3& to_eye, const MeshLights& lights) {
  if (n.dot(to_eye) < 0) n = -n;  // two-sided: the inside of a body is lit too
  const double key = std::max(n.dot(lights.key), 0.0);
  const double fill = std::max(n.dot(lights.fill), 0.0);
  const Vec3 h = (lights.key + to_eye).normalized();
  const double spec = std::pow(std::max(n.dot(h), 0.0), 48.0);
  const double diffuse = 0.42 + 0.50 * key + 0.18 * fill;
  const auto channel = [&](float c) { return float(std::clamp(c * diffuse + 0.16 * spec, 0.0, 1.0)); };
  return {channel(color.r), channel(color.g), channel(color.b), color.a};
}

}  // namespace geofig::render
