// camera: {fit: content}, without GL: after the fit every mark of the panel,
// labels' boxes included, lies within the margins; on one axis it touches
// both (as large as the panel allows), on the other it is centred; a
// perspective camera keeps its direction and field of view; a label wider
// than half the panel goes beside the drawing; what cannot be framed leaves
// the camera as it was.
#include <gtest/gtest.h>

#include "draw/camera_fit.h"
#include "draw/screen_ink.h"
#include "draw/test_bitmap.h"

namespace geofig::draw {
namespace {

constexpr double kMargin = 10;

Panel panel_with(Projection projection) {
  Panel p;
  p.viewport = {0, 0, 400, 300};
  p.camera.projection = projection;
  p.camera.eye = Vec3(5, -6, 4);
  p.camera.target = Vec3(0, 0, 0);
  p.camera.up = Vec3(0, 0, 1);
  p.camera.fov_y_deg = 30;
  p.camera.ortho_height = 50;  // far too large: the content a speck
  Polyline l;
  l.points = {Vec3(0, 0, 0), Vec3(1, 0.2, 0), Vec3(1.2, 1, 0.5)};
  l.width_pt = 2;
  p.polylines.push_back(l);
  Point q;
  q.position = Vec3(-0.4, 0.3, 1.1);
  q.radius_pt = 3;
  p.points.push_back(q);
  Label lab;
  lab.anchor = Vec3(1.2, 1, 0.5);
  lab.placement = Anchor::right;
  lab.offset_pt = 3;
  lab.bitmap = test_label_bitmap("label", 12);
  p.labels.push_back(lab);
  return p;
}

// The pixel box of all the panel's marks with their extents, as the fitted camera projects them.
struct Box {
  double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
};
Box content_box(const Panel& p) {
  Box b;
  for (const ContentMark& m : panel_content(p, 1.0)) {
    const Vec2 q = pixel_of(p.camera, p.viewport, m.at);
    b.x0 = std::min(b.x0, q.x() - m.left);
    b.x1 = std::max(b.x1, q.x() + m.right);
    b.y0 = std::min(b.y0, q.y() - m.up);
    b.y1 = std::max(b.y1, q.y() + m.down);
  }
  return b;
}

void expect_framed(const Panel& p) {
  const Box b = content_box(p);
  const double w = p.viewport.width, h = p.viewport.height;
  EXPECT_GE(b.x0, kMargin - 1e-6);
  EXPECT_LE(b.x1, w - kMargin + 1e-6);
  EXPECT_GE(b.y0, kMargin - 1e-6);
  EXPECT_LE(b.y1, h - kMargin + 1e-6);
  const bool tight_x = b.x0 < kMargin + 0.5 && b.x1 > w - kMargin - 0.5;
  const bool tight_y = b.y0 < kMargin + 0.5 && b.y1 > h - kMargin - 0.5;
  EXPECT_TRUE(tight_x || tight_y) << "as large as the panel allows: " << b.x0 << " " << b.x1 << " " << b.y0 << " " << b.y1;
  if (!tight_x) {
    EXPECT_NEAR(b.x0, w - b.x1, 0.5) << "centred across";
  }
  if (!tight_y) {
    EXPECT_NEAR(b.y0, h - b.y1, 0.5) << "centred up and down";
  }
}

TEST(CameraFit, OrthographicFramesTheContentWithItsLabels) {
  Panel p = panel_with(Projection::orthographic);
  const Vec3 direction = (p.camera.target - p.camera.eye).normalized();
  ASSERT_TRUE(fit_panel_to_content(p, 1.0, kMargin));
  expect_framed(p);
  EXPECT_LT(p.camera.ortho_height, 5) << "zoomed in from 50";
  EXPECT_LT(((p.camera.target - p.camera.eye).normalized() - direction).norm(), 1e-12) << "the same direction";
}

TEST(CameraFit, PerspectiveKeepsItsDirectionAndFieldOfView) {
  for (const double start : {0.5, 40.0}) {  // from too close and from far away
    Panel p = panel_with(Projection::perspective);
    p.camera.eye = p.camera.target + start * Vec3(5, -6, 4).normalized();
    const Vec3 direction = (p.camera.target - p.camera.eye).normalized();
    ASSERT_TRUE(fit_panel_to_content(p, 1.0, kMargin));
    expect_framed(p);
    EXPECT_LT(((p.camera.target - p.camera.eye).normalized() - direction).norm(), 1e-12);
    EXPECT_EQ(p.camera.fov_y_deg, 30);
    for (const ContentMark& m : panel_content(p, 1.0)) EXPECT_GT(view_depth(p.camera, m.at), 0) << "all in front of the eye";
  }
}

TEST(CameraFit, ATagKeepsTheContentBelowIt) {
  Panel p = panel_with(Projection::orthographic);
  Label tag;
  tag.in_pixels = true;
  tag.anchor = Vec3(12, 10, 0);
  tag.placement = Anchor::below_right;
  tag.offset_pt = 0;
  tag.bitmap = test_label_bitmap("(a)", 12);
  p.labels.push_back(tag);
  ASSERT_TRUE(fit_panel_to_content(p, 1.0, kMargin));
  EXPECT_GE(content_box(p).y0, 10 + tag.bitmap.height + 0.5 * kMargin - 1e-6);
}

TEST(CameraFit, ALabelMoreThanHalfThePanelWideIsFramedBesideTheDrawing) {
  for (const Projection projection : {Projection::orthographic, Projection::perspective}) {
    Panel p = panel_with(projection);
    p.labels[0].bitmap = test_label_bitmap("x = 1.23 b1 + 4.56 b2 + 7.89 b3", 12);
    ASSERT_GT(p.labels[0].bitmap.width, 0.5 * p.viewport.width) << "wider than the half right of the centre";
    ASSERT_LT(p.labels[0].bitmap.width, p.viewport.width - 2 * kMargin - 20);
    ASSERT_TRUE(fit_panel_to_content(p, 1.0, kMargin));
    expect_framed(p);
  }
}

TEST(CameraFit, WhatCannotBeFramedLeavesTheCamera) {
  Panel empty;
  empty.viewport = {0, 0, 400, 300};
  const Camera before = empty.camera;
  EXPECT_FALSE(fit_panel_to_content(empty, 1.0, kMargin));
  Panel speck = empty;  // all at one point: no scale to choose
  Point q;
  speck.points.push_back(q);
  EXPECT_FALSE(fit_panel_to_content(speck, 1.0, kMargin));
  Panel huge = panel_with(Projection::orthographic);  // a label wider than the panel
  huge.labels[0].bitmap = test_label_bitmap("a label far too long for the panel it is in", 24);
  EXPECT_FALSE(fit_panel_to_content(huge, 1.0, kMargin));
  for (const Panel* p : {&empty, &speck}) {
    EXPECT_EQ(p->camera.eye, before.eye);
    EXPECT_EQ(p->camera.target, before.target);
  }
  EXPECT_EQ(huge.camera.ortho_height, 50);
}

}  // namespace
}  // namespace geofig::draw
