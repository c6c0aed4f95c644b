// Values of the scene language: numbers, vectors, 3x3 matrices, rigid
// motions and quaternions [q1, q2, q3, q4] (q1 the scalar part, as in the
// notes' § 7.3, any norm: -q and q p are values of their own), and the records of named objects, whose fields are referred to by
// path (beta.b1).
#pragma once

#include <map>
#include <string>
#include <variant>
#include <vector>

#include "geometry/motion.h"
#include "geometry/types.h"

namespace geofig::scene {

using geometry::Mat3;
using geometry::Vec3;

using geometry::Motion;
using Quaternion = geometry::Vec4;
using Value = std::variant<double, Vec3, Mat3, std::string, Motion, Quaternion>;

const char* type_name(const Value& v);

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

}  // namespace geofig::scene
