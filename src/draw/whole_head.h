// A shaded cone head decided as a whole against the glass it lies in (ink on
// glass, docs/decisions.md): a translucent surface passing through the head
// stands either in front of all of it or behind all of it, as it stands at
// the head's anchor, so the head is never cut in two tones by the surface.
// The raster renderer (render/panel_work.cpp) holds the glass at the head's
// pixels to that answer; a back end drawing the head itself asks the same.
#pragma once

#include <vector>

#include "draw/camera.h"
#include "draw/primitives.h"
#include "draw/view_tessellation.h"

namespace geofig::draw {

enum class HeadAcrossGlass {
  uncut,     // no translucent surface passes through the head at its anchor
  in_front,  // the head lies on the surface there or in front of it: all of it in front
  behind,    // the surface is in front of the anchor: all of the head behind it
};

// How the glass through a head stands to it, and how far the glass that does
// not cut it lies, along the line of sight through its anchor: by parameters
// along that line (unit length, growing away from the eye, 0 at the anchor),
// the nearest surface met beyond the head's ball (infinity: none) and the
// nearest before it (minus infinity: none). A depth for the whole head
// between these keeps that glass as it is (in front of it or behind it).
struct HeadDecision {
  HeadAcrossGlass across = HeadAcrossGlass::uncut;
  Vec3 sight = Vec3::UnitZ();  // the line of sight's direction at the anchor
  double clear_behind = 0, clear_in_front = 0;
};

// Along the line of sight through the head's anchor, the translucent surface
// met nearest the anchor within the head's ball decides: in front of the
// anchor by more than draw::look::kInkDepthBias of its eye depth, the head is
// behind it; else the head lies on it or in front (the rule points and flat
// heads follow, draw/look.h).
HeadDecision cone_head_across_glass(const ConeHead& head, const Camera& camera,
                                    const std::vector<const Mesh*>& translucent);

// A cone arrow's shaft lying in glass (a vector in a glass plane) decided as
// a whole, as a stroke lying on a surface is across its width: a translucent
// surface that cuts the shaft's cylinder wherever the line of sight through a
// point of its axis meets it, and stands at each such point on the axis or
// behind it (within draw::look::kInkDepthBias of its eye depth), is behind
// all of the shaft; one in front of the axis there by more, in front of all
// of it. A surface the axis crosses (it cuts the shaft at some points and is
// clear of it at others) leaves the shaft uncut: it is decided pixel by
// pixel, the part of it behind the surface behind it.
struct ShaftDecision {
  HeadAcrossGlass across = HeadAcrossGlass::uncut;
  Vec3 sight = Vec3::UnitZ();  // the line of sight's direction at the shaft's middle
  // How far in eye depth the shaft may move towards the side decided and
  // stay on its side of every surface that does not cut it (infinity: none
  // is there), from its cylinder's near or far side.
  double clear = 0;
};

ShaftDecision cone_shaft_across_glass(const ConeHead& arrow, const Camera& camera,
                                      const std::vector<const Mesh*>& translucent);

// The direction the camera looks, along which eye depth is measured.
Vec3 view_direction(const Camera& camera);

}  // namespace geofig::draw
