// DrawList text dumps: what a figure draws, checked without a GPU.
#include <gtest/gtest.h>

#include "draw/dump.h"
#include "draw/primitive_sheet.h"
#include "draw/tessellate.h"

namespace geofig::draw {
namespace {

TEST(Dump, SmallListIsStable) {
  DrawList list;
  list.width_px = 400;
  list.height_px = 300;
  list.dpi = 150;
  Camera cam;
  cam.projection = Projection::orthographic;
  cam.eye = Vec3(0, 0, 5);
  cam.up = Vec3(0, 1, 0);
  cam.ortho_height = 3;
  Panel p = full_image_panel(list, cam);
  Polyline l;
  l.points = {Vec3(0, 0, 0), Vec3(1, 0.5, 0)};
  l.dash = {3, 2};
  l.object_id = 7;
  p.polylines.push_back(l);
  Arc arc;
  arc.radius = 0.5;
  arc.angle = 1.5;
  arc.object_id = 9;
  p.arcs.push_back(arc);
  Surface disc;
  disc.shape = SurfaceShape::disc;
  disc.radius = 2;
  disc.object_id = 10;
  p.surfaces.push_back(disc);
  Arrow a;
  a.from = Vec3(0, 0, 0);
  a.to = Vec3(-1, 0, 0);
  a.color = *parse_hex_color("#1f5fbf");
  a.object_id = 8;
  p.arrows.push_back(a);
  Point q;
  q.position = Vec3(0.25, -0.5, 0);
  q.hollow = true;
  p.points.push_back(q);
  list.panels.push_back(p);
  EXPECT_EQ(dump(list),
            "figure 400x300 dpi 150 background rgba(1, 1, 1, 1)\n"
            "panel 0 viewport 0 0 400 300\n"
            "  camera orthographic eye (0, 0, 5) target (0, 0, 0) up (0, 1, 0) height 3\n"
            "  surface #10 disc center (0, 0, 0) axis (0, 0, 1) r 2 rgba(0.6, 0.7, 0.85, 1) lit\n"
            "  polyline #7 width 0.8pt rgba(0, 0, 0, 1) hidden dashed dash 3 2\n"
            "    (0, 0, 0) (1, 0.5, 0)\n"
            "  arc #9 center (0, 0, 0) axis (0, 0, 1) from (1, 0, 0) r 0.5 angle 1.5 width 0.8pt rgba(0, 0, 0, 1) "
            "hidden dashed\n"
            "  arrow #8 flat (0, 0, 0) -> (-1, 0, 0) shaft 1 head 7x4.5pt rgba(0.121569, 0.372549, 0.74902, 1) "
            "hidden dashed\n"
            "  point #0 (0.25, -0.5, 0) r 2pt rgba(0, 0, 0, 1) hollow hidden faded\n");
}

TEST(Dump, PrimitiveSheetListsEveryKind) {
  const std::string d = dump(primitive_sheet());
  for (const char* kind : {"mesh #", "polyline #", "arrow #", "point #", "label #", " cone ", " flat ", "outline",
                           "hidden dashed", "hidden faded", "orthographic", "perspective", "hollow", " dash "}) {
    EXPECT_NE(d.find(kind), std::string::npos) << kind;
  }
}

TEST(Color, ParsesHex) {
  EXPECT_EQ(parse_hex_color("#ff0000"), (Rgba{1, 0, 0, 1}));
  EXPECT_EQ(parse_hex_color("#00000080")->a, 128.0f / 255.0f);
  EXPECT_FALSE(parse_hex_color("ff0000"));
  EXPECT_FALSE(parse_hex_color("#ff00"));
  EXPECT_FALSE(parse_hex_color("#gg0000"));
}

TEST(SideBySide, CoversTheWidthExactly) {
  const auto v = side_by_side(1001, 300, 3);
  ASSERT_EQ(v.size(), 3u);
  EXPECT_EQ(v[0].x, 0);
  EXPECT_EQ(v[2].x + v[2].width, 1001);
  EXPECT_EQ(v[1].x, v[0].x + v[0].width);
}

TEST(PanelGrid, RowsOfColumnsTileTheImage) {
  const auto v = panel_grid(1000, 601, 7, 4);  // 4 + 3 panels
  ASSERT_EQ(v.size(), 7u);
  EXPECT_EQ(v[3].x + v[3].width, 1000);
  EXPECT_EQ(v[4].x, 0);
  EXPECT_EQ(v[4].y, v[0].height);
  EXPECT_EQ(v[6].y + v[6].height, 601);
  EXPECT_EQ(v[6].x, v[2].x) << "the last row starts at the left, in the same cells";
  EXPECT_EQ(panel_grid(900, 300, 3, 3)[1].x, side_by_side(900, 300, 3)[1].x);
  EXPECT_EQ(panel_grid(900, 300, 3, 9).size(), 3u) << "more columns than panels is one row";
}

TEST(PanelGrid, WidthsAreSharesOfTheirRow) {
  const auto v = panel_grid(900, 300, 2, 2, {2, 1});
  EXPECT_EQ(v[0].width, 600);
  EXPECT_EQ(v[1].x, 600);
  EXPECT_EQ(v[1].width, 300);
  const auto g = panel_grid(1000, 600, 5, 3, {1, 3, 1, 2, 2});  // a short last row: its empty cell weighs 1
  EXPECT_EQ(g[1].x, 200);
  EXPECT_EQ(g[2].x + g[2].width, 1000);
  EXPECT_EQ(g[3].width, 400);
  EXPECT_EQ(g[4].x + g[4].width, 800);
  const auto equal = panel_grid(1001, 601, 7, 4, {1, 1, 1, 1, 1, 1, 1});
  const auto plain = panel_grid(1001, 601, 7, 4);
  for (size_t i = 0; i < 7; ++i) {
    EXPECT_EQ(equal[i].x, plain[i].x);
    EXPECT_EQ(equal[i].width, plain[i].width);
  }
}

}  // namespace
}  // namespace geofig::draw
