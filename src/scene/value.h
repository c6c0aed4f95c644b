// Values of the scene language: numbers, vectors, 3x3 matrices, rigid
// motions and quaternions [q1, q2, q3, q4] (q1 the scalar part, as in the
// notes' § 7.3, any norm: -q and q p are values of their own), and the records of named objects, whose fields are referred to by
// path (beta.b1).
//
// Vectors, matrices and motions of the plane are values of their own, not
// padded ones of space: [x, y], the 2x2 R of eq. 4.10, the plane motion
// x -> R x + o' of eq. 4.7 with 2x2 R and o' in R^2. They are what a label,
// `print` and `inspect` show. Where a plane value meets one of space, or is
// drawn, it is the plane z = 0 of space (embedded(), below).
#pragma once

#include <map>
#include <string>
#include <variant>
#include <vector>

#include "geometry/motion.h"
#include "geometry/types.h"

namespace geofig::scene {

using geometry::Mat2;
using geometry::Mat3;
using geometry::Vec2;
using geometry::Vec3;

using geometry::Motion;
using Quaternion = geometry::Vec4;

// A rigid motion of the plane, y = R x + o' (eq. 4.7 with the R of eq. 4.10).
struct PlaneMotion {
  Mat2 R;
  Vec2 o_prime;
};

using Value = std::variant<double, Vec3, Mat3, std::string, Motion, Quaternion, Vec2, Mat2, PlaneMotion>;

const char* type_name(const Value& v);

// 2 for a vector, matrix or motion of the plane, 3 for one of space, 0 for
// a number, a word or a quaternion.
int dimension_of_value(const Value& v);

// The plane as z = 0 of space: (x, y) -> (x, y, 0); A -> [[A, 0], [0, 1]],
// which keeps z; (R, o') -> ([[R, 0], [0, 1]], (o', 0)). Values of space and
// the others are returned as they are.
Vec3 embedded(const Vec2& v);
Mat3 embedded(const Mat2& A);
Motion embedded(const PlaneMotion& m);
Value embedded(const Value& v);

// Back into the plane: the top left of a value of space that keeps z = 0,
// as every product and inverse of embedded plane values does.
Vec2 in_plane(const Vec3& v);
Mat2 in_plane(const Mat3& A);
PlaneMotion in_plane(const Motion& m);
Value in_plane(const Value& v);

// A named object computed by the core: its kind ("basis", "rotation"…) and
// its fields in order. `main` names the field a bare reference stands for
// (a point's position, a vector's value); empty when there is none.
struct Record {
  std::string kind;
  std::vector<std::pair<std::string, Value>> fields;
  std::string main;
  const Value* field(const std::string& name) const;
  void set(const std::string& name, Value v);
};

// A field that holds a vector of the plane or of space, as a vector of
// space (a plane one at z = 0): where a record's vectors are drawn.
Vec3 vector_field(const Record& r, const std::string& name);

}  // namespace geofig::scene
