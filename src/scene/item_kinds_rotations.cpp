// The rotation families drawn as a whole: the axis of motion (§ 29-31) and the
// diagrams of the rotation space (Fig. 7.2), each in a file of its own.
#include "scene/item_kind.h"

namespace geofig::scene {

namespace {

using namespace item_marks;

void build_axis_of_motion(ItemContext& x) {
  [[maybe_unused]] auto& [r, item, spec, kind, c, s, panel, figure, at] = x;
  axis_of_motion(r, spec, c, s, panel);
}

void build_rotation_space(ItemContext& x) {
  [[maybe_unused]] auto& [r, item, spec, kind, c, s, panel, figure, at] = x;
  rotation_space(r, spec, c, s, panel);
}

}  // namespace

std::vector<ItemKind> rotation_kinds() {
  return {
      {"axis_of_motion", {}, build_axis_of_motion},
      {"rotation_space", {"radius"}, build_rotation_space},
  };
}

}  // namespace geofig::scene
