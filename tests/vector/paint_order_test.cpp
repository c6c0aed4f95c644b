// The painter's order within a pass (draw::look::PaintGroup): a surface's
// own outline is painted under the ink that lies on the surface, and a point
// over the lines that meet it, in the PNG and in the rasterised PDF alike.
// A vector lying along a glass plane's edge is its own colour down the
// middle, not pinstriped by the edge, and a vector crossing the edge is not
// crossed out by it. Before, the edge and the vector were ordered by
// their mean depths, and the edge, nearer on average, went down the middle of
// the vector along it (no pixel of its centre line was its own colour).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "draw/seen_figure.h"
#include "golden/image.h"
#include "render/renderer.h"
#include "scene_raster.h"

namespace geofig::vector {
namespace {

using draw::Vec2;
using draw::Vec3;

// The share of the samples of the arrow from `from` to `to` (world), at
// fractions `t0` to `t1` of its length every quarter pixel, whose pixel on
// its centre line is the arrow's own colour (within 0.06 in each channel).
double own_colour_share(const golden::Pixels& img, const draw::ViewTransform& view, const draw::Arrow& arrow, double t0,
                        double t1) {
  const Vec2 a = view.world_to_pixel(arrow.from).head<2>(), b = view.world_to_pixel(arrow.to).head<2>();
  const double len = (b - a).norm();
  int all = 0, own = 0;
  for (double s = t0 * len; s <= t1 * len; s += 0.25) {
    ++all;
    own += same_colour(pixel_at(img, a + (s / len) * (b - a)), arrow.color);
  }
  EXPECT_GT(all, 20);
  return double(own) / std::max(all, 1);
}

TEST(PaintOrder, InkLyingAlongOrAcrossASurfacesEdgeIsDrawnOverTheEdge) {
  render::Renderer renderer(render::Backend::osmesa);
  const draw::DrawList list = scene_list(
      "figure: {size: [1200, 900], dpi: 300}\n"
      "camera: {elevation: 30, azimuth: -60, fov: 28, fit: content}\n"
      "draw:\n"
      "  - {plane: {span: [[1.5, 0, 0], [0, 1.5, 0]]}, opacity: 0.35, color: sky}\n"
      "  - {vector: [1.5, 0, 0], at: [0, 1.5, 0], color: blue, width: 2}\n"
      "  - {vector: [0, 1.2, 0], at: [0.75, 1.2, 0], color: red, width: 2}\n");
  const auto& arrows = list.panels.at(0).arrows;
  ASSERT_EQ(arrows.size(), 2u);
  const draw::ViewTransform view = draw::see_figure(list).views[0].view;
  // The red vector crosses the far edge (y = 1.5) at a quarter of its length,
  // most of it beyond the plane: farther on average than the plane's outline.
  const Vec2 ra = view.world_to_pixel(arrows[1].from).head<2>(), rb = view.world_to_pixel(arrows[1].to).head<2>();
  const double around = 4 / (rb - ra).norm();  // 4 px each side of the crossing
  for (const auto& [format, img] : png_and_pdf(list, renderer)) {
    // Along the edge: the shaft from its tail to before its head.
    EXPECT_GT(own_colour_share(img, view, arrows[0], 0.05, 0.8), 0.98) << format << ": the vector along the edge";
    EXPECT_GT(own_colour_share(img, view, arrows[1], 0.25 - around, 0.25 + around), 0.98)
        << format << ": the vector across the edge";
  }
}

// A dot where two vectors start and a line ends, all lying in the plane z = 0
// seen from above at a slant: the lines, nearer on average than the dot, were
// painted over it. Inside the dot (away from its anti-aliased rim) every pixel
// is the dot's colour.
TEST(PaintOrder, APointIsDrawnOverTheLinesThatMeetIt) {
  render::Renderer renderer(render::Backend::osmesa);
  const draw::DrawList list = scene_list(
      "figure: {size: [900, 700], dpi: 300}\n"
      "camera: {elevation: 35, azimuth: -60, target: [0, 0, 0], distance: 4, fov: 30}\n"
      "draw:\n"
      "  - {point: [0, 0, 0], color: red, radius: 4}\n"
      "  - {vector: [1, 0, 0], color: blue, width: 2}\n"
      "  - {vector: [0, 1, 0], color: blue, width: 2}\n"
      "  - {segment: [[-1, -0.5, 0], [0, 0, 0]], color: black, width: 1.5}\n");
  ASSERT_EQ(list.panels.at(0).points.size(), 1u);
  const draw::Point& dot = list.panels[0].points[0];
  const draw::ViewTransform view = draw::see_figure(list).views[0].view;
  const Vec2 c = view.world_to_pixel(dot.position).head<2>();
  const double inside = dot.radius_pt * list.dpi / 72.0 - 2;  // px, clear of the rim
  ASSERT_GT(inside, 8);
  for (const auto& [format, img] : png_and_pdf(list, renderer)) {
    int all = 0, own = 0;
    for (double y = -inside; y <= inside; y += 1) {
      for (double x = -inside; x <= inside; x += 1) {
        if (x * x + y * y > inside * inside) continue;
        ++all;
        own += same_colour(pixel_at(img, c + Vec2(x, y)), dot.color);
      }
    }
    EXPECT_EQ(own, all) << format << ": pixels inside the dot not its colour";
  }
}

// A line that only crosses a dot on screen, passing a third of the way from
// the dot to the eye, keeps its place by depth: it covers the dot (the centre
// pixel is the line's colour), while the dot still covers the line that ends
// at it. Painting every point after all line art put the dot over the line in
// front of it.
TEST(PaintOrder, ALineInFrontOfAPointCoversIt) {
  render::Renderer renderer(render::Backend::osmesa);
  const std::string head =
      "figure: {size: [900, 700], dpi: 300}\n"
      "camera: {elevation: 35, azimuth: -60, target: [0, 0, 0], distance: 4, fov: 30}\n"
      "draw:\n"
      "  - {point: [0, 0, 0], color: red, radius: 4}\n"
      "  - {segment: [[-1, -0.5, 0], [0, 0, 0]], color: black, width: 1.5}\n";
  const Vec3 eye = scene_list(head).panels.at(0).camera.eye;
  // Through the point a third of the way to the eye, across the line of sight.
  const Vec3 c = eye / 3.0, across = eye.cross(Vec3::UnitZ()).normalized() * 0.4;
  const draw::DrawList list = scene_list(head + "  - {segment: [" + yaml_point(c - across) + ", " + yaml_point(c + across) +
                                         "], color: blue, width: 3}\n");
  const auto& lines = list.panels.at(0).polylines;
  ASSERT_EQ(lines.size(), 2u);
  const draw::ViewTransform view = draw::see_figure(list).views[0].view;
  const Vec2 dot = view.world_to_pixel(Vec3::Zero()).head<2>();
  ASSERT_LT((view.world_to_pixel(c).head<2>() - dot).norm(), 1.0);  // it crosses the dot's centre on screen
  for (const auto& [format, img] : png_and_pdf(list, renderer)) {
    EXPECT_TRUE(same_colour(pixel_at(img, dot), lines[1].color)) << format << ": the dot is painted over the line in front of it";
  }
}

}  // namespace
}  // namespace geofig::vector
