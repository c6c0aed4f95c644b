// Numerical tolerances of the geometry core, in one place.
#pragma once

namespace geofig::geometry {

// A basis whose smallest singular value is below this fraction of its largest
// is treated as dependent: its matrix is singular to working precision.
inline constexpr double kIndependenceTolerance = 1e-10;

// A matrix is accepted as a rotation when ||R^T R - I||_F and |det R - 1| are
// both below this (eq. 4.24, 4.26). Loose enough for numbers a lecturer types
// as expressions (cos(pi/3)), tight enough that four-digit decimals such as
// 0.7071 are refused rather than silently drawn as a slightly wrong rotation.
inline constexpr double kRotationTolerance = 1e-6;

// A vector shorter than this is "zero" when it has to give a direction.
inline constexpr double kZeroLength = 1e-12;

}  // namespace geofig::geometry
