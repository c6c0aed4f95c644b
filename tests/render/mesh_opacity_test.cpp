// A mesh read from a file takes `opacity` as every other surface does: glass
// the paper shows through, not an opaque body that drops the option.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "figure/figure_drawlist.h"
#include "render/renderer.h"
#include "scene/loader.h"

namespace geofig::render {
namespace {

const std::filesystem::path kDir = std::filesystem::path(GEOFIG_BINARY_DIR) / "test-output" / "mesh-opacity";

// The unit cube about the origin as an OBJ file, its faces turned outwards.
void write_cube_obj(const std::filesystem::path& file) {
  std::ofstream out(file);
  for (int i = 0; i < 8; ++i) {
    out << "v " << ((i & 1) ? 0.5 : -0.5) << ' ' << ((i & 2) ? 0.5 : -0.5) << ' ' << ((i & 4) ? 0.5 : -0.5) << '\n';
  }
  out << "f 1 3 4 2\nf 5 6 8 7\nf 1 2 6 5\nf 3 7 8 4\nf 1 5 7 3\nf 2 4 8 6\n";
}

// The cube seen straight from the front, filling the middle of a white paper.
Image cube(const std::string& opacity_line) {
  std::filesystem::create_directories(kDir);
  write_cube_obj(kDir / "cube.obj");
  const std::string text =
      "figure: {size: [300, 300], dpi: 150}\n"
      "camera: {eye: [0, -6, 0], target: [0, 0, 0], up: [0, 0, 1], fov: 30}\n"
      "draw:\n"
      "  - mesh: {file: cube.obj}\n"
      "    color: '#3050c0'\n" +
      opacity_line;
  const scene::Figure f = scene::load_scene_text(text, (kDir / "cube.yaml").string());
  const typeset::Typesetter t;
  Renderer r(Backend::osmesa);
  return r.render(figure::figure_to_drawlist(f, t)).image;
}

int red_at_centre(const Image& img) { return img.pixel(150, 150)[0]; }

TEST(MeshOpacity, ATranslucentMeshLetsThePaperThrough) {
  const int opaque = red_at_centre(cube(""));
  const int one = red_at_centre(cube("    opacity: 1\n"));
  const int glass = red_at_centre(cube("    opacity: 0.35\n"));
  EXPECT_EQ(one, opaque) << "opacity 1 is the default, opaque";
  EXPECT_LT(opaque, 120) << "the opaque cube is its own dark blue";
  // Two faces of 0.35 over white: 1 - 0.65^2 = 0.58 of the blue, red about 0.42 * 255 + 0.58 * 48 = 135 or more.
  EXPECT_GT(glass, opaque + 60) << "the paper shows through the glass cube";
}

// A robot's link meshes take the robot's `opacity` with the rest of what it draws.
TEST(MeshOpacity, ARobotsLinksTurnToGlassWithTheRobot) {
  const std::string urdf = std::string(GEOFIG_SOURCE_DIR) + "/scenes/robots/six-axis-arm.urdf";
  const typeset::Typesetter t;
  for (const double opacity : {1.0, 0.4}) {
    const scene::Figure f = scene::load_scene_text("draw:\n  - robot: {urdf: " + urdf + "}\n    opacity: " +
                                                       std::to_string(opacity) + "\n",
                                                   (kDir / "robot.yaml").string());
    const draw::DrawList list = figure::figure_to_drawlist(f, t);
    ASSERT_FALSE(list.panels.at(0).meshes.empty());
    for (const draw::Mesh& m : list.panels.at(0).meshes) EXPECT_FLOAT_EQ(m.color.a, float(opacity));
  }
}

}  // namespace
}  // namespace geofig::render
