#include "draw/tessellate.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numbers>

namespace geofig::draw {

namespace {
constexpr double kPi = std::numbers::pi;

// Two unit vectors completing `axis` (unit) to a right-handed frame.
void frame_around(const Vec3& axis, Vec3& e1, Vec3& e2) {
  e1 = axis.unitOrthogonal();
  e2 = axis.cross(e1);
}

uint32_t index_of(const Mesh& m) { return uint32_t(m.positions.size()); }

void add_cap(Mesh& m, const Vec3& center, const Vec3& normal, const Vec3& e1, const Vec3& e2, double r, int n,
             bool flip) {
  const uint32_t c = index_of(m);
  m.positions.push_back(center);
  m.normals.push_back(normal);
  for (int i = 0; i <= n; ++i) {
    const double a = 2 * kPi * i / n;
    m.positions.push_back(center + r * (std::cos(a) * e1 + std::sin(a) * e2));
    m.normals.push_back(normal);
  }
  for (int i = 0; i < n; ++i) {
    const uint32_t a = c + 1 + uint32_t(i), b = a + 1;
    if (flip) m.indices.insert(m.indices.end(), {c, b, a});
    else m.indices.insert(m.indices.end(), {c, a, b});
  }
}
}  // namespace

int segments_for_radius(double radius_px) {
  if (!(radius_px > 0)) return 12;
  // chord error r (1 - cos(pi / n)) <= 0.25 px
  const double c = 1.0 - 0.25 / radius_px;
  // Clamped as a double: for a huge radius acos(c) is 0 and the quotient infinite.
  const double n = c <= 0 ? 12 : std::ceil(kPi / std::acos(std::clamp(c, -1.0, 1.0)));
  return int(std::clamp(n, 12.0, 512.0));
}

Mesh sphere(const Vec3& center, double radius, int segments) {
  Mesh m;
  const int rings = std::max(6, segments / 2);
  for (int i = 0; i <= rings; ++i) {
    const double phi = kPi * i / rings;  // from the north pole
    for (int j = 0; j <= segments; ++j) {
      const double th = 2 * kPi * j / segments;
      const Vec3 n(std::sin(phi) * std::cos(th), std::sin(phi) * std::sin(th), std::cos(phi));
      m.positions.push_back(center + radius * n);
      m.normals.push_back(n);
    }
  }
  m.convex = true;
  const uint32_t row = uint32_t(segments + 1);
  for (int i = 0; i < rings; ++i) {
    for (int j = 0; j < segments; ++j) {
      const uint32_t a = uint32_t(i) * row + uint32_t(j), b = a + row;
      if (i != 0) m.indices.insert(m.indices.end(), {a, b, a + 1});
      if (i != rings - 1) m.indices.insert(m.indices.end(), {a + 1, b, b + 1});
    }
  }
  return m;
}

Mesh hemisphere(const Vec3& center, double radius, const Vec3& side_in, int segments) {
  Mesh m;
  const Vec3 side = side_in.normalized();
  Vec3 e1, e2;
  frame_around(side, e1, e2);
  const int rings = std::max(3, segments / 4);
  for (int i = 0; i <= rings; ++i) {
    const double phi = 0.5 * kPi * i / rings;  // from the pole to the rim
    for (int j = 0; j <= segments; ++j) {
      const double th = 2 * kPi * j / segments;
      const Vec3 n = std::sin(phi) * (std::cos(th) * e1 + std::sin(th) * e2) + std::cos(phi) * side;
      m.positions.push_back(center + radius * n);
      m.normals.push_back(n);
    }
  }
  const uint32_t row = uint32_t(segments + 1);
  for (int i = 0; i < rings; ++i) {
    for (int j = 0; j < segments; ++j) {
      const uint32_t a = uint32_t(i) * row + uint32_t(j), b = a + row;
      if (i != 0) m.indices.insert(m.indices.end(), {a, b, a + 1});
      m.indices.insert(m.indices.end(), {a + 1, b, b + 1});
    }
  }
  m.convex = true;
  return m;
}

Mesh cylinder_band(const Vec3& center, const Vec3& axis_in, double radius, double z0, double z1, int segments) {
  Mesh m;
  const Vec3 axis = axis_in.normalized();
  Vec3 e1, e2;
  frame_around(axis, e1, e2);
  for (int j = 0; j <= segments; ++j) {
    const double a = 2 * kPi * j / segments;
    const Vec3 n = std::cos(a) * e1 + std::sin(a) * e2;
    m.positions.push_back(center + z0 * axis + radius * n);
    m.normals.push_back(n);
    m.positions.push_back(center + z1 * axis + radius * n);
    m.normals.push_back(n);
  }
  for (int j = 0; j < segments; ++j) {
    const uint32_t a = uint32_t(2 * j);
    m.indices.insert(m.indices.end(), {a, a + 2, a + 1, a + 1, a + 2, a + 3});
  }
  m.convex = true;  // part of a cylinder's boundary
  return m;
}

Mesh cylinder(const Vec3& base, const Vec3& top, double radius, int segments, bool capped) {
  const Vec3 d = top - base;
  const double h = d.norm();
  const Vec3 axis = d / h;
  Mesh m = cylinder_band(base, axis, radius, 0.0, h, segments);
  m.convex = true;
  if (capped) {
    Vec3 e1, e2;
    frame_around(axis, e1, e2);
    add_cap(m, base, -axis, e1, e2, radius, segments, true);
    add_cap(m, top, axis, e1, e2, radius, segments, false);
  }
  return m;
}

Mesh cone(const Vec3& base, const Vec3& tip, double radius, int segments, bool capped) {
  Mesh m;
  const Vec3 d = tip - base;
  const double h = d.norm();
  const Vec3 axis = d / h;
  Vec3 e1, e2;
  frame_around(axis, e1, e2);
  // Smooth normals of the lateral surface: tilted towards the axis by the
  // half-angle; the tip gets one vertex per segment so shading stays smooth.
  const double slope = radius / h;
  for (int j = 0; j <= segments; ++j) {
    const double a = 2 * kPi * j / segments;
    const Vec3 radial = std::cos(a) * e1 + std::sin(a) * e2;
    const Vec3 n = (radial + slope * axis).normalized();
    m.positions.push_back(base + radius * radial);
    m.normals.push_back(n);
    m.positions.push_back(tip);
    m.normals.push_back(n);
  }
  for (int j = 0; j < segments; ++j) {
    const uint32_t a = uint32_t(2 * j);
    m.indices.insert(m.indices.end(), {a, a + 2, a + 1});
  }
  if (capped) add_cap(m, base, -axis, e1, e2, radius, segments, true);
  m.convex = true;
  return m;
}

Mesh disc(const Vec3& center, const Vec3& normal, double radius, int segments) {
  Mesh m;
  const Vec3 n = normal.normalized();
  Vec3 e1, e2;
  frame_around(n, e1, e2);
  add_cap(m, center, n, e1, e2, radius, segments, false);
  m.convex = true;
  return m;
}

Mesh parallelogram(const Vec3& origin, const Vec3& u, const Vec3& v) {
  Mesh m;
  const Vec3 n = u.cross(v).normalized();
  m.positions = {origin, origin + u, origin + u + v, origin + v};
  m.normals = {n, n, n, n};
  m.indices = {0, 1, 2, 0, 2, 3};
  m.convex = true;
  return m;
}

void append(Mesh& a, const Mesh& b) {
  const uint32_t base = index_of(a);
  a.convex = a.positions.empty() && b.convex;  // a union of convex parts is not convex in general
  a.positions.insert(a.positions.end(), b.positions.begin(), b.positions.end());
  a.normals.insert(a.normals.end(), b.normals.begin(), b.normals.end());
  for (uint32_t i : b.indices) a.indices.push_back(base + i);
}

}  // namespace geofig::draw
