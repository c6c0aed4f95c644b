// The CPU halves of the renderer, without GL: the InkBuilder (strokes, points
// and flat arrows as analytic quads in target pixels) and prepare_panel (a
// panel's meshes and ink split and laid out for the GPU passes).
#include <gtest/gtest.h>

#include <cmath>

#include "draw/panel_view.h"
#include "render/ink_builder.h"
#include "render/panel_work.h"

namespace geofig::render {
namespace {

using draw::Vec2;
using draw::Vec3;

draw::Camera front_camera() {
  draw::Camera c;
  c.projection = draw::Projection::orthographic;
  c.eye = Vec3(0, 0, 10);
  c.target = Vec3(0, 0, 0);
  c.up = Vec3(0, 1, 0);
  c.ortho_height = 4;  // 100 px per unit in a 400 px high viewport
  return c;
}

const draw::Viewport kViewport{0, 0, 400, 400};

draw::ViewTransform front_view() { return draw::make_view_transform(front_camera(), kViewport, 1, 20); }

// The pixel rectangle the vertices [begin, end) cover.
std::pair<Vec2, Vec2> bounds(const std::vector<InkVertex>& v, size_t begin, size_t end) {
  Vec2 lo(1e9, 1e9), hi(-1e9, -1e9);
  for (size_t i = begin; i < end; ++i) {
    lo = lo.cwiseMin(Vec2(v[i].pixel[0], v[i].pixel[1]));
    hi = hi.cwiseMax(Vec2(v[i].pixel[0], v[i].pixel[1]));
  }
  return {lo, hi};
}

TEST(InkBuilder, AStrokeIsOneQuadAroundItsSegmentWithItsStyle) {
  InkBuilder b(front_view(), front_camera(), 2.0);  // 2 px per pt
  draw::Polyline l;
  l.points = {Vec3(-1, 0, 0), Vec3(1, 0, 0)};
  l.width_pt = 1.5f;
  l.hidden = draw::HiddenStyle::faded;
  l.object_id = 7;
  b.polyline(l);
  ASSERT_EQ(b.primitives(), 1u);
  const auto v = b.sorted_vertices();
  ASSERT_EQ(v.size(), 6u);  // two triangles
  const auto [lo, hi] = bounds(v, 0, 6);
  // From x = 100 to 300 at y = 200, widened by half the width (1.5 px) and the 1.5 px ramp.
  EXPECT_NEAR(lo.x(), 100 - 3.0, 1e-4);
  EXPECT_NEAR(hi.x(), 300 + 3.0, 1e-4);
  EXPECT_NEAR(lo.y(), 200 - 3.0, 1e-4);
  EXPECT_NEAR(hi.y(), 200 + 3.0, 1e-4);
  EXPECT_EQ(v[0].style[0], float(InkKind::stroke));
  EXPECT_FLOAT_EQ(v[0].style[1], 1.5f);
  EXPECT_EQ(v[0].style[2], float(draw::HiddenStyle::faded));
  EXPECT_EQ(v[0].style[3], 7.0f);
  EXPECT_FLOAT_EQ(v[0].geom0[0], 100.0f);  // the exact segment, for the shader's coverage
  EXPECT_FLOAT_EQ(v[0].geom0[2], 300.0f);
}

TEST(InkBuilder, DashesAreInPixelsAndContinueAlongThePath) {
  InkBuilder b(front_view(), front_camera(), 2.0);
  draw::Polyline l;
  l.points = {Vec3(-1, 0, 0), Vec3(0, 0, 0), Vec3(0, 1, 0)};
  l.dash = {3};
  b.polyline(l);
  const auto v = b.sorted_vertices();
  ASSERT_EQ(v.size(), 12u);
  EXPECT_FLOAT_EQ(v[0].dash[0], 6.0f);  // 3 pt at 2 px/pt
  EXPECT_FLOAT_EQ(v[0].dash[1], 6.0f);  // one number: equal on and off
  EXPECT_FLOAT_EQ(v[0].geom1[0], 0.0f);
  EXPECT_FLOAT_EQ(v[6].geom1[0], 100.0f) << "the second segment's dashes start where the first's ended";
}

TEST(InkBuilder, APointIsASquareAroundItsDisc) {
  InkBuilder b(front_view(), front_camera(), 2.0);
  draw::Point p;
  p.position = Vec3(0.5, 0.5, 0);
  p.radius_pt = 2;
  b.point(p);
  const auto v = b.sorted_vertices();
  ASSERT_EQ(v.size(), 6u);
  EXPECT_EQ(v[0].style[0], float(InkKind::point));
  EXPECT_FLOAT_EQ(v[0].geom0[0], 250.0f);
  EXPECT_FLOAT_EQ(v[0].geom0[1], 150.0f);  // y down
  EXPECT_FLOAT_EQ(v[0].geom0[2], 4.0f);
  const auto [lo, hi] = bounds(v, 0, 6);
  EXPECT_NEAR(hi.x() - lo.x(), 2 * (4 + 1.5), 1e-4);
}

TEST(InkBuilder, AFlatArrowEndsExactlyAtItsTip) {
  InkBuilder b(front_view(), front_camera(), 2.0);
  draw::Arrow a;
  a.from = Vec3(-1, 0, 0);
  a.to = Vec3(1, 0, 0);
  b.flat_arrow(a);
  ASSERT_EQ(b.primitives(), 1u);
  const auto v = b.sorted_vertices();
  ASSERT_EQ(v.size(), 12u);  // the shaft's quad and the head's
  const InkVertex& head = v[6];
  EXPECT_EQ(head.style[0], float(InkKind::triangle));
  EXPECT_FLOAT_EQ(head.geom0[0], 300.0f);  // the tip
  EXPECT_FLOAT_EQ(head.geom0[1], 200.0f);
  // The shaft stops under the head, short of the tip.
  EXPECT_LT(v[0].geom0[2], 300.0f);
  EXPECT_GT(v[0].geom0[2], 300.0f - a.head_length_pt * 2.0f);
}

TEST(InkBuilder, PrimitivesAreSortedFarToNearAndStableWhenLevel) {
  draw::Camera c = front_camera();
  const auto view = draw::make_view_transform(c, kViewport, 1, 20);
  InkBuilder b(view, c, 1.0);
  draw::Point near_point, far_point, level_a, level_b;
  near_point.position = Vec3(0, 0, 5);
  near_point.object_id = 1;
  far_point.position = Vec3(0, 0, -5);
  far_point.object_id = 2;
  level_a.position = Vec3(1, 0, 0);
  level_a.object_id = 3;
  level_b.position = Vec3(-1, 0, 0);
  level_b.object_id = 4;
  for (const auto* p : {&near_point, &level_a, &far_point, &level_b}) b.point(*p);
  const auto v = b.sorted_vertices();
  ASSERT_EQ(v.size(), 24u);
  EXPECT_EQ(v[0].style[3], 2.0f);   // the far one first
  EXPECT_EQ(v[6].style[3], 3.0f);   // then the two at one depth, in their drawing order
  EXPECT_EQ(v[12].style[3], 4.0f);
  EXPECT_EQ(v[18].style[3], 1.0f);  // the near one last
}

TEST(InkBuilder, WhatIsBehindTheEyeIsNotDrawn) {
  draw::Camera c;
  c.eye = Vec3(0, -5, 0);
  c.target = Vec3(0, 0, 0);
  c.up = Vec3(0, 0, 1);
  InkBuilder b(draw::make_view_transform(c, kViewport, 0.1, 20), c, 1.0);
  draw::Point p;
  p.position = Vec3(0, -10, 0);  // behind the eye
  b.point(p);
  draw::Polyline l;
  l.points = {Vec3(0, -10, 0), Vec3(0, -8, 1)};  // wholly behind
  b.polyline(l);
  EXPECT_TRUE(b.sorted_vertices().empty());
}

draw::Mesh triangle(float alpha) {
  draw::Mesh m;
  m.positions = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0)};
  m.indices = {0, 1, 2};
  m.color.a = alpha;
  return m;
}

TEST(PanelWork, MeshesAreSplitIntoOpaqueAndTranslucentWithTheirRectangles) {
  draw::Panel panel;
  panel.viewport = kViewport;
  panel.camera = front_camera();
  panel.meshes = {triangle(1.0f), triangle(0.4f), triangle(1.0f)};
  const PanelWork w = prepare_panel(panel, draw::tessellate_for_view(panel, 1.0), 1, 1.0);
  EXPECT_EQ(w.opaque.size(), 2u);
  EXPECT_EQ(w.translucent.size(), 1u);
  EXPECT_EQ(w.translucent_rects.size(), 1u);
  EXPECT_EQ(w.mesh_vertices.size(), 9u);
  EXPECT_EQ(w.mesh_indices.size(), 9u);
  // The triangle covers x 200..300 and y 100..200 on screen (y down); the rectangle holds it.
  EXPECT_LE(w.opaque_rect.x0, 200);
  EXPECT_GE(w.opaque_rect.x1, 300);
  EXPECT_LE(w.opaque_rect.y0, 100);
  EXPECT_GE(w.opaque_rect.y1, 200);
  EXPECT_LE(w.opaque_rect.x1, 310);
  EXPECT_TRUE(w.translucent_rects[0].overlaps(w.opaque_rect));
  // Its tiles hold the triangle and stay within the rectangle.
  ASSERT_FALSE(w.opaque_tiles.empty());
  PixelRect tiles;
  for (const PixelRect& t : w.opaque_tiles) {
    EXPECT_GE(t.x0, w.opaque_rect.x0);
    EXPECT_LE(t.x1, w.opaque_rect.x1);
    EXPECT_GE(t.y0, w.opaque_rect.y0);
    EXPECT_LE(t.y1, w.opaque_rect.y1);
    tiles.add(t);
  }
  EXPECT_LE(tiles.x0, 200);
  EXPECT_GE(tiles.x1, 300);
  EXPECT_LE(tiles.y0, 100);
  EXPECT_GE(tiles.y1, 200);
}

TEST(PanelWork, ConeArrowsBecomeMeshesAndFlatArrowsInk) {
  draw::Panel panel;
  panel.viewport = kViewport;
  panel.camera = front_camera();
  draw::Arrow cone, flat;
  cone.head = draw::ArrowHead::cone;
  cone.to = Vec3(1, 0, 0);
  flat.to = Vec3(0, 1, 0);
  panel.arrows = {cone, flat};
  const PanelWork w = prepare_panel(panel, draw::tessellate_for_view(panel, 1.0), 1, 1.0);
  EXPECT_EQ(w.opaque.size(), 1u) << "the cone arrow is a shaded mesh";
  EXPECT_EQ(w.ink.size(), 12u) << "the flat arrow is a shaft quad and a head quad";
}

TEST(PanelWork, TheViewIsThePanelsScaledByTheSupersampling) {
  draw::Panel panel;
  panel.viewport = draw::Viewport{10, 20, 300, 200};
  panel.camera = front_camera();
  panel.points.resize(1);
  const PanelWork w = prepare_panel(panel, draw::tessellate_for_view(panel, 1.0), 3, 1.0);
  EXPECT_EQ(w.view.viewport.x, 30);
  EXPECT_EQ(w.view.viewport.width, 900);
  const draw::DepthRange d = draw::fit_depth_range(panel, {}, {});
  EXPECT_EQ(w.near, d.near);
  EXPECT_EQ(w.far, d.far);
  // Sizes in points scale with the target: the point's radius is in target pixels.
  EXPECT_FLOAT_EQ(w.ink[0].geom0[2], 3.0f * panel.points[0].radius_pt);
}

}  // namespace
}  // namespace geofig::render
