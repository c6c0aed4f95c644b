// Where two lines meet: the step of the ruler constructions of § 3.1 that
// finds a point by aligning and translating rulers, e.g. the product ab of
// two geometric scalars, found where the parallel to the line through 1 and
// a drawn through b meets the line of a (Fig. 3.2(b), similar triangles).
#pragma once

#include "geometry/result.h"
#include "geometry/types.h"

namespace geofig::geometry {

// A line x = through + s direction, in the coordinates of one system.
struct Line {
  Vec3 through;
  Vec3 direction;
};

struct LineIntersection {
  Vec3 point;
  double s = 0;  // point = first.through + s first.direction
  double t = 0;  // point = second.through + t second.direction
};

// The common point of two lines of the plane or of space. Fails for a zero
// direction, for parallel lines (no point, or every point), and for skew lines
// in space that pass each other at more than `tolerance` (relative to the size
// of the configuration) instead of meeting.
Result<LineIntersection> intersect(const Line& first, const Line& second, double tolerance = 1e-9);

}  // namespace geofig::geometry
