// One vertex of the GL ink (shaders/ink.vert reads these locations in this
// order): a quad's corner and the exact shape it carries for the fragment
// shader's analytic coverage (render/ink_builder.h).
#pragma once

namespace geofig::render {

struct InkVertex {
  float pixel[3];  // x, y in target pixels (y down), NDC depth
  float geom0[4];
  float geom1[4];
  float style[4];  // kind, half width px, hidden style, object id (exact in a float below 2^24)
  float color[4];
  float dash[4];
  // A stroke drawn as a whole (draw/whole_mark.h): x, y (target pixels) and
  // NDC depth of its path's other point, and w where it stands: 1 after this
  // segment, 2 before it, 3 none (the path is this segment); w 0: an ordinary
  // stroke, decided along its centre line.
  float whole[4];
};

}  // namespace geofig::render
