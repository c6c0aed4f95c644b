// Labels placed off the ink, without GL: a label on a line moves to the
// nearest free side, a second at the same anchor to the next, a centred one
// stays, and each keeps its preferred side where that is free.
#include <gtest/gtest.h>

#include <algorithm>
#include <optional>
#include <utility>

#include "draw/label_halo.h"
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

// Below the anchor the glyphs keep more than their halo's width off the line
// (free by the glyphs alone), but the halo, a whole number of pixels round
// them, reaches its ink and cuts a gap into it: placement takes another side,
// by the measure lint reports by (draw/label_halo.h), and there the halo
// hides none of the line.
TEST(LabelPlacement, ALabelWhoseHaloWouldCutAnotherItemsLineTakesAnotherSide) {
  // The line's centre 0.7 px above a pixel row's edge: 2.8 px from the glyphs'
  // last row, beyond their halo_pt of 1.5 px from its edge, within the halo's 2 px of its ink.
  const auto scene = [](double y) {
    DrawList list = one_line();
    for (Vec3& p : list.panels[0].polylines[0].points) p.y() = 0.007;
    list.panels[0].labels = {label_at(Vec3(0, y, 0), Anchor::below, 2)};
    return list;
  };
  const auto halo_at = [](const Label& l, const SeenFigure& f) {
    const Vec2 o = label_origin(l, label_anchor_px(l, f.views[0].view), f.px_per_pt());
    return std::pair(LabelHalo(l, label_ink(l, o), f.px_per_pt()), label_ink(l, o));
  };
  // Coming down towards the line, the first height where the halo below the
  // anchor hides more of it than lint allows.
  std::optional<double> height;
  for (double y = 0.4; y > 0 && !height; y -= 0.002) {
    const SeenFigure f = see_figure(scene(y));
    const auto [halo, ink] = halo_at(f.list.panels[0].labels[0], f);
    if (halo_hides_ink(f.list, f.list.panels[0].labels[0], halo, panel_ink(f.list.panels[0], f.views[0], 1.0).strokes[0], 1.0)) {
      height = y;
    }
  }
  ASSERT_TRUE(height);
  SeenFigure figure = see_figure(scene(*height));
  const InkStroke line = panel_ink(figure.list.panels[0], figure.views[0], 1.0).strokes[0];
  // There no glyph is on the line, nor within its halo's width of it: only the halo would flaw it.
  const float halo_px = figure.list.panels[0].labels[0].halo_pt;
  for (const auto& [x, y] : halo_at(figure.list.panels[0].labels[0], figure).second.pixels) {
    ASSERT_GT(line.distance(Vec2(x + 0.5, y + 0.5)), line.half_width + halo_px);
  }
  place_labels(figure);
  const Label& placed = figure.list.panels[0].labels[0];
  EXPECT_NE(placed.placement, Anchor::below);
  const auto [halo, ink] = halo_at(placed, figure);
  EXPECT_FALSE(halo_hides_ink(figure.list, placed, halo, line, 1.0)) << "placed " << int(placed.placement);
  EXPECT_LE(halo.hidden_pixels(line), halo_hidden_threshold_px(1.0));
}

// Placement sees what the reader sees: a line behind an opaque square, drawn
// `hidden: hide`, is not there, so a label keeps its preferred side on it; the
// same line drawn on top (or dashed, its dashes there) still moves it.
TEST(LabelPlacement, InkAnOpaqueSurfaceHidesAndThatIsNotDrawnIsNotThere) {
  const auto placed = [](HiddenStyle style) {
    DrawList list = one_line();
    list.panels[0].polylines[0].hidden = style;
    Mesh square;  // in front of the line, all over it
    square.positions = {Vec3(-2.5, -2, 1), Vec3(2.5, -2, 1), Vec3(2.5, 2, 1), Vec3(-2.5, 2, 1)};
    square.indices = {0, 1, 2, 0, 2, 3};
    square.color = Rgba{0.8f, 0.8f, 0.8f, 1.0f};
    square.object_id = 9;
    list.panels[0].meshes.push_back(square);
    list.panels[0].labels = {label_at(Vec3(0, 0, 0), Anchor::right, 2)};
    SeenFigure figure = see_figure(list);
    place_labels(figure);
    return figure.list.panels[0].labels[0].placement;
  };
  EXPECT_EQ(placed(HiddenStyle::hide), Anchor::right) << "the line is not drawn there";
  EXPECT_NE(placed(HiddenStyle::on_top), Anchor::right) << "drawn over the square, the line is there";
  EXPECT_NE(placed(HiddenStyle::dashed), Anchor::right) << "its dashes are there";
}

// Two glyphs with a gap between them, "y =" as a reader sees it: one label.
Label two_glyphs() {
  Label l;
  l.text = "y =";
  l.bitmap.width = 30;
  l.bitmap.height = 10;
  l.bitmap.coverage.assign(300, 0);
  for (int y = 0; y < 10; ++y) {
    for (int x : {0, 1, 2, 3, 26, 27, 28, 29}) l.bitmap.coverage[size_t(y * 30 + x)] = 255;
  }
  return l;
}

TEST(LabelRegion, TheGapBetweenTwoGlyphsIsPartOfTheLabel) {
  const Label l = two_glyphs();
  const LabelInk ink = label_ink(l, Vec2(100, 50));
  const LabelInk region = label_region(l, Vec2(100, 50));
  EXPECT_EQ(ink.pixels.size(), 80u);
  EXPECT_EQ(region.pixels.size(), 300u);  // the glyphs joined row by row
  EXPECT_EQ(region.x0, 100);
  EXPECT_EQ(region.x1, 129);
  // Row by row, left to right, as label_ink: what placement dilates run by run.
  EXPECT_TRUE(std::is_sorted(region.pixels.begin(), region.pixels.end(),
                             [](const auto& a, const auto& b) { return a.second != b.second ? a.second < b.second : a.first < b.first; }));
}

TEST(LabelRegion, AStrokeBetweenTwoGlyphsMovesTheLabel) {
  DrawList list = one_line();
  // A vertical line where the gap of the label at its preferred side (right of (0.5, 1)) falls.
  list.panels[0].polylines[0].points = {Vec3(0.68, -1.4, 0), Vec3(0.68, 1.4, 0)};
  Label l = two_glyphs();
  l.anchor = Vec3(0.5, 1, 0);
  l.placement = Anchor::right;
  l.offset_pt = 3;
  l.movable = true;
  l.object_id = 2;
  list.panels[0].labels = {l};
  SeenFigure seen = see_figure(std::move(list));
  const double line_x = seen.views[0].view.world_to_pixel(Vec3(0.68, 0, 0)).x();
  // Before placement the line runs through the gap, between the glyphs, touching neither.
  const Vec2 before = label_origin(l, label_anchor_px(l, seen.views[0].view), seen.px_per_pt());
  ASSERT_GT(line_x, before.x() + 6);
  ASSERT_LT(line_x, before.x() + 24);
  place_labels(seen);
  const Label& moved = seen.list.panels[0].labels[0];
  const Vec2 after = label_origin(moved, label_anchor_px(moved, seen.views[0].view), seen.px_per_pt());
  EXPECT_TRUE(line_x < after.x() - 1 || line_x > after.x() + 31) << "the line still runs through the label at x " << after.x();
}

}  // namespace
}  // namespace geofig::draw
