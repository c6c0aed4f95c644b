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
};

}  // namespace geofig::render
