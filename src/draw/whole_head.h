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

// Along the line of sight through the head's anchor, the translucent surface
// met nearest the anchor within the head's ball decides: in front of the
// anchor by more than draw::look::kInkDepthBias of its eye depth, the head is
// behind it; else the head lies on it or in front (the rule points and flat
// heads follow, draw/look.h).
HeadAcrossGlass cone_head_across_glass(const ConeHead& head, const Camera& camera,
                                       const std::vector<const Mesh*>& translucent);

// The direction the camera looks, along which eye depth is measured.
Vec3 view_direction(const Camera& camera);

}  // namespace geofig::draw
