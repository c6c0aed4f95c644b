// Labels placed off the ink, without GL: a label on a line moves to the
// nearest free side, a second at the same anchor to the next, a centred one
// stays, and each keeps its preferred side where that is free.
#include <gtest/gtest.h>

#include "draw/label_placement.h"
#include "draw/screen_ink.h"
#include "draw/test_bitmap.h"

namespace geofig::draw {
namespace {

DrawList one_line() {
  DrawList list;
  list.width_px = 400;
  list.height_px = 300;
  list.dpi = 72;  // a point is a pixel
  Camera cam;
  cam.projection = Projection::orthographic;
  cam.eye = Vec3(0, 0, 10);
  cam.target = Vec3::Zero();
  cam.up = Vec3(0, 1, 0);
  cam.ortho_height = 3;
  list.panels.push_back(full_image_panel(list, cam));
  Polyline l;  // across the middle
  l.points = {Vec3(-2, 0, 0), Vec3(2, 0, 0)};
  l.width_pt = 2;
  l.object_id = 1;
  list.panels[0].polylines.push_back(l);
  return list;
}

Label label_at(const Vec3& at, Anchor preferred, int id) {
  Label l;
  l.text = "x";
  l.anchor = at;
  l.placement = preferred;
  l.offset_pt = 3;
  l.bitmap = test_label_bitmap("xx", 12);
  l.movable = preferred != Anchor::center;
  l.object_id = id;
  return l;
}

TEST(LabelPlacement, ALabelOnALineGoesToTheNearestFreeSideAndASecondToTheNext) {
  DrawList list = one_line();
  list.panels[0].labels = {label_at(Vec3(0, 0, 0), Anchor::right, 2), label_at(Vec3(0, 0, 0), Anchor::right, 3),
                           label_at(Vec3(0, 0.8, 0), Anchor::above_left, 4), label_at(Vec3(1, 0, 0), Anchor::center, 5)};
  SeenFigure figure = see_figure(list);
  place_labels(figure);
  const auto& ls = figure.list.panels[0].labels;
  // Right of the anchor is on the line; the diagonals next to it bring the
  // glyphs within their halo's width of it (2.1 px down, 1 + 1.5 needed).
  EXPECT_EQ(ls[0].placement, Anchor::below) << "clockwise, the next side clear of the line";
  EXPECT_EQ(ls[1].placement, Anchor::above) << "below is taken by the first label";
  EXPECT_EQ(ls[2].placement, Anchor::above_left) << "free where it prefers to be";
  EXPECT_EQ(ls[3].placement, Anchor::center) << "a centred label stays";
  // None of the moved ones touches the line or another.
  const ViewGeometry& seen = figure.views[0];
  const PanelInk ink = panel_ink(figure.list.panels[0], seen, 1.0);
  for (int i = 0; i < 3; ++i) {
    const LabelInk li = label_ink(ls[size_t(i)], label_origin(ls[size_t(i)], label_anchor_px(ls[size_t(i)], seen.view), 1.0));
    for (const auto& [x, y] : li.pixels) EXPECT_GT(ink.strokes[0].distance(Vec2(x + 0.5, y + 0.5)), ink.strokes[0].half_width);
  }
  // The same list placed again gives the same places.
  DrawList again = one_line();
  again.panels[0].labels = {label_at(Vec3(0, 0, 0), Anchor::right, 2), label_at(Vec3(0, 0, 0), Anchor::right, 3),
                            label_at(Vec3(0, 0.8, 0), Anchor::above_left, 4), label_at(Vec3(1, 0, 0), Anchor::center, 5)};
  SeenFigure placed_again = see_figure(again);
  place_labels(placed_again);
  for (size_t i = 0; i < ls.size(); ++i) EXPECT_EQ(placed_again.list.panels[0].labels[i].placement, ls[i].placement);
}

}  // namespace
}  // namespace geofig::draw
