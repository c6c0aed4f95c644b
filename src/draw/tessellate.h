// Tessellators for the surfaces and curves of figures. Each takes the number
// of segments around a circle; segments_for_radius chooses it from the size
// on screen so a circle looks round at any zoom and costs little when small.
#pragma once

#include <vector>

#include "draw/primitives.h"

namespace geofig::draw {

// Segments around a circle of the given radius in pixels so the chord error
// stays below a quarter pixel; at least 12, at most 512.
int segments_for_radius(double radius_px);

// Geometry only; callers set colour and shading on the returned mesh.
Mesh sphere(const Vec3& center, double radius, int segments);
// The half of a sphere on the side of `side` (a unit vector), open at its rim.
Mesh hemisphere(const Vec3& center, double radius, const Vec3& side, int segments);
Mesh cylinder(const Vec3& base, const Vec3& top, double radius, int segments, bool capped = true);
Mesh cone(const Vec3& base, const Vec3& tip, double radius, int segments, bool capped = true);
Mesh disc(const Vec3& center, const Vec3& normal, double radius, int segments);
Mesh parallelogram(const Vec3& origin, const Vec3& u, const Vec3& v);

// A lateral band of a cylinder with axis through `center` along `axis`, from
// height z0 to z1 (for the rotation-space cylinder), open at both ends.
Mesh cylinder_band(const Vec3& center, const Vec3& axis, double radius, double z0, double z1, int segments);

// Appends b to a (indices shifted).
void append(Mesh& a, const Mesh& b);

}  // namespace geofig::draw
