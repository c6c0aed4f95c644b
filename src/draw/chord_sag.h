// How far a polyline sampled from a smooth curve strays from the curve, per
// segment: a curve lying on a surface (a path on a sphere) is drawn by its
// chords, and a chord of a curve bent towards a convex surface passes inside
// it by up to its sagitta. Ink is asked whether it lies on a surface with
// that much more tolerance along such a segment (docs/decisions.md, "Ink on
// glass"), so the chords of a curve on a glass sphere's front are not taken
// for ink behind it (ghost dashes).
#pragma once

#include <cmath>
#include <vector>

#include "draw/primitives.h"

namespace geofig::draw {

// Turns larger than this at a vertex are the polyline's own corners (a
// polygon, a right-angle mark), not a curve's sampling: no tolerance from them.
inline constexpr double kCurveSampleTurnRad = 0.5;

// One value per segment (i, i + 1), the closing one too when `closed`: the
// sagitta of the circle through the segment with the turn at its ends,
// c * turn / 8 for a chord of length c (a chord c of a circle of radius R
// turns by c / R and stands c^2 / (8 R) from the arc), in world units.
inline std::vector<double> chord_sags(const std::vector<Vec3>& pts, bool closed) {
  const size_t n = pts.size();
  std::vector<double> sags(n < 2 ? 0 : closed ? n : n - 1, 0.0);
  if (n < 3) return sags;
  const auto turn_at = [&](size_t i) {  // the turn at vertex i, 0 at an open path's ends
    if (!closed && (i == 0 || i == n - 1)) return 0.0;
    const Vec3 in = pts[i] - pts[(i + n - 1) % n], out = pts[(i + 1) % n] - pts[i];
    if (in.norm() < 1e-15 || out.norm() < 1e-15) return 0.0;
    const double t = std::atan2(in.cross(out).norm(), in.dot(out));
    return t <= kCurveSampleTurnRad ? t : 0.0;
  };
  for (size_t i = 0; i < sags.size(); ++i) {
    const double c = (pts[(i + 1) % n] - pts[i]).norm();
    sags[i] = c * std::max(turn_at(i), turn_at((i + 1) % n)) / 8;
  }
  return sags;
}

}  // namespace geofig::draw
