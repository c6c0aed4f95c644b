// One table of the kinds of `let:` objects, as the `draw:` items have
// (item_kind.h): a kind is its name, its builder, and the other spellings a
// lecturer may reach for that are written with it (`quaternion` is a way to
// write a rotation). "unknown object, did you mean" and the hints come from
// the same entries. The kinds are split by family, a file each
// (object_kinds_*.cpp). Internal to geofig::scene.
#pragma once

#include <string>
#include <variant>
#include <vector>

#include "geometry/types.h"
#include "scene/yaml_access.h"

namespace geofig::scene {

// What a definition gives: a number becomes a parameter, anything else a record.
using Definition = std::variant<double, Record>;

// A word that is no kind of its own, and how what it means is written.
struct ObjectSpelling {
  const char* written;
  const char* hint;
};

struct ObjectKind {
  const char* name;
  Definition (*build)(const Reader& r, const YAML::Node& args);
  std::vector<ObjectSpelling> spellings;
};

// The families: the affine spaces (points, vectors, bases, frames,
// coordinates, linear functions, lines), and the motions (rotations in every
// representation, motions, their axes, moved points, robots).
std::vector<ObjectKind> space_object_kinds();
std::vector<ObjectKind> motion_object_kinds();

// Every kind, in the families' order.
const std::vector<ObjectKind>& object_kind_table();

// Shared by the families.
// A name that must refer to an object of one kind (a dual basis is a basis).
const Record& object_of(const Reader& r, const YAML::Node& n, const char* kind);
// The vectors of a basis or frame record as the columns of a 3 x dimension matrix.
geometry::MatX basis_matrix(const Record& b);
int dimension_of(const Record& b);

}  // namespace geofig::scene
