// One table of the kinds of `draw:` items: a kind is its name, the item keys
// it takes beyond the common ones, and its builder; the kinds are split by
// family, a file each (item_kinds_*.cpp). A new kind is one entry in one
// table, and "unknown item / unknown field, did you mean" comes from the same
// entries. Internal to geofig::scene.
#pragma once

#include <string>
#include <vector>

#include "scene/item_marks.h"

namespace geofig::scene {

// What a builder works on.
struct ItemContext {
  Reader& r;
  const YAML::Node& item;    // the whole item: {vector: [1, 0, 0], color: blue}
  const YAML::Node& spec;    // the value of its kind's key
  const std::string& kind;   // the kind's name, as written
  const item_marks::Common& c;
  const StyleSpec& s;
  PanelSpec& panel;
  Figure& figure;
  Vec3 at;                   // its `at:`, or the origin
};

struct ItemKind {
  const char* name;
  std::vector<const char*> keys;  // item keys of its own, besides the common ones, the kind and `at`
  void (*build)(ItemContext&);
};

// The families: marks (vectors, points, lines, arcs, labels, rulers), surfaces
// (planes, spheres, discs, boxes, meshes), bases and frames, data (trails, CSV
// points), the rotation families (axis of motion, rotation space), and robots
// (chains, screws, ellipsoids), and measures (boxes, angles, dimension lines).
std::vector<ItemKind> mark_kinds();
std::vector<ItemKind> surface_kinds();
std::vector<ItemKind> basis_kinds();
std::vector<ItemKind> data_kinds();
std::vector<ItemKind> rotation_kinds();
std::vector<ItemKind> robot_kinds();
std::vector<ItemKind> measure_kinds();  // boxes, angle marks, dimension lines

// Every kind, in the families' order.
const std::vector<ItemKind>& item_kind_table();
const ItemKind* find_item_kind(const std::string& name);

}  // namespace geofig::scene
