// A box's edges on pixels: seen edges solid, the edges behind its faces
// dashed, whether the faces are opaque or translucent, as the renderer's depth
// decides (the edges are inked over the faces they bound).
#include <gtest/gtest.h>

#include <string>

#include "figure/figure_drawlist.h"
#include "render/renderer.h"
#include "scene/loader.h"

namespace geofig::render {
namespace {

// The unit cube about the origin seen straight from the front (eye on -y): the
// front face fills the middle, and the back face's top edge, smaller by
// perspective, lies inside it. At 300 px and a 30 degree field of view the
// front top edge projects to row 150 - 560 * 0.5 / 5.5 = 99, the back one to
// 150 - 560 * 0.5 / 6.5 = 107.
Image cube(const std::string& opacity) {
  const std::string text =
      "figure: {size: [300, 300], dpi: 150}\n"
      "camera: {eye: [0, -6, 0], target: [0, 0, 0], up: [0, 0, 1], fov: 30}\n"
      "draw:\n"
      "  - box: {origin: [-0.5, -0.5, -0.5], span: [[1, 0, 0], [0, 1, 0], [0, 0, 1]]}\n"
      "    color: '#e0e0e0'\n"
      "    opacity: " + opacity + "\n";
  const scene::Figure f = scene::load_scene_text(text, "box.yaml");
  const typeset::Typesetter t;
  Renderer r(Backend::osmesa);
  return r.render(figure::figure_to_drawlist(f, t)).image;
}

// Whether the column x has edge ink within two rows of `row`: the edges are
// 0.45 of the faces' grey (about 110 seen, 130 hidden behind an opaque face,
// 165 dimmed behind a translucent one), the faces 215 and lighter.
bool ink_near(const Image& img, int x, int row) {
  for (int y = row - 2; y <= row + 2; ++y) {
    const uint8_t* q = img.pixel(x, y);
    if (q[0] < 190 && q[1] < 190 && q[2] < 190) return true;
  }
  return false;
}

void expect_front_solid_back_dashed(const Image& img, const char* what) {
  int front_gaps = 0, back_ink = 0, back_gaps = 0;
  for (int x = 150 - 30; x <= 150 + 30; ++x) {
    front_gaps += !ink_near(img, x, 99);
    (ink_near(img, x, 107) ? back_ink : back_gaps) += 1;
  }
  EXPECT_EQ(front_gaps, 0) << what << ": the front top edge is seen, solid";
  EXPECT_GT(back_ink, 8) << what << ": the back top edge is drawn";
  EXPECT_GT(back_gaps, 8) << what << ": in dashes, hidden behind the front face";
}

TEST(BoxEdges, HiddenEdgesDashedBehindOpaqueFaces) { expect_front_solid_back_dashed(cube("1"), "opaque"); }

TEST(BoxEdges, HiddenEdgesDashedBehindTranslucentFaces) { expect_front_solid_back_dashed(cube("0.3"), "translucent"); }

}  // namespace
}  // namespace geofig::render
