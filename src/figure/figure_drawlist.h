// An evaluated scene (scene::Figure) as a DrawList: marks become primitives,
// surfaces are tessellated for their size on screen, labels are typeset,
// meshes are loaded. Label and mesh errors come back as SceneErrors at the
// position of their text in the scene file.
#pragma once

#include "draw/draw_list.h"
#include "scene/figure.h"
#include "typeset/typesetter.h"

namespace geofig::figure {

draw::DrawList figure_to_drawlist(const scene::Figure& figure, const typeset::Typesetter& typesetter);

}  // namespace geofig::figure
