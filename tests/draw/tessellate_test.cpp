// Tessellators and the camera: geometry checks without a GPU.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "draw/camera.h"
#include "draw/tessellate.h"
#include "draw/view_tessellation.h"

namespace geofig::draw {
namespace {

TEST(Tessellate, FinenessFollowsScreenSize) {
  EXPECT_EQ(segments_for_radius(1.0), 12);
  EXPECT_GT(segments_for_radius(200.0), segments_for_radius(20.0));
  EXPECT_LE(segments_for_radius(1e9), 512);
  // chord error at the chosen count stays below a quarter pixel
  for (double r : {10.0, 50.0, 300.0}) {
    const int n = segments_for_radius(r);
    if (n < 512) {
      EXPECT_LE(r * (1 - std::cos(std::numbers::pi / n)), 0.25 + 1e-12) << r;
    }
  }
}

TEST(Tessellate, SphereLiesOnItsSurface) {
  const Vec3 c(1, 2, 3);
  const Mesh m = sphere(c, 0.5, 32);
  ASSERT_EQ(m.positions.size(), m.normals.size());
  for (size_t i = 0; i < m.positions.size(); ++i) {
    EXPECT_NEAR((m.positions[i] - c).norm(), 0.5, 1e-12);
    EXPECT_NEAR(m.normals[i].norm(), 1.0, 1e-12);
    EXPECT_GT(m.normals[i].dot(m.positions[i] - c), 0.0);  // outward
  }
  EXPECT_TRUE(m.convex);
  EXPECT_EQ(m.indices.size() % 3, 0u);
}

TEST(Tessellate, ConeTipIsExact) {
  const Mesh m = cone(Vec3(0, 0, 0), Vec3(0, 0, 2), 0.3, 16);
  bool tip = false;
  for (const Vec3& p : m.positions) tip |= (p - Vec3(0, 0, 2)).norm() == 0.0;
  EXPECT_TRUE(tip);
}

Camera front_orthographic(double height) {
  Camera c;
  c.projection = Projection::orthographic;
  c.eye = Vec3(0, 0, 5);
  c.up = Vec3(0, 1, 0);
  c.ortho_height = height;
  return c;
}

TEST(ViewTessellation, ArcTurnsRightHanded) {
  Arc a;
  a.radius = 2;
  a.angle = std::numbers::pi / 2;
  a.segments = 64;
  a.object_id = 3;
  const Polyline l = arc_polyline(a, front_orthographic(4), Viewport{0, 0, 400, 400});
  ASSERT_EQ(l.points.size(), 65u);
  EXPECT_NEAR((l.points.front() - Vec3(2, 0, 0)).norm(), 0, 1e-12);
  EXPECT_NEAR((l.points.back() - Vec3(0, 2, 0)).norm(), 0, 1e-12);
  for (const Vec3& p : l.points) EXPECT_NEAR(p.norm(), 2.0, 1e-12);
  EXPECT_EQ(l.object_id, 3) << "the stroke keeps the arc's look";
}

TEST(ViewTessellation, ArcWithoutASampleCountIsAsFineAsItsSizeOnScreen) {
  Arc a;
  a.radius = 1;
  a.angle = 2 * std::numbers::pi;
  const Viewport vp{0, 0, 800, 800};
  const size_t small = arc_polyline(a, front_orthographic(40), vp).points.size();
  const size_t large = arc_polyline(a, front_orthographic(2.5), vp).points.size();
  EXPECT_GT(large, small) << "a circle 16 times larger on screen needs more segments";
  // Every chord stays within a quarter pixel of the circle (segments_for_radius's promise).
  const Polyline l = arc_polyline(a, front_orthographic(2.5), vp);
  const double px_per_unit = 800 / 2.5;
  for (size_t i = 1; i < l.points.size(); ++i) {
    const double sagitta = 1 - (0.5 * (l.points[i - 1] + l.points[i])).norm();
    EXPECT_LT(sagitta * px_per_unit, 0.25);
  }
}

TEST(ViewTessellation, SurfacesAreTessellatedForTheirSizeOnScreen) {
  Surface s;
  s.shape = SurfaceShape::sphere;
  s.color = Rgba{1, 0, 0, 0.5f};
  s.object_id = 4;
  const Viewport vp{0, 0, 800, 800};
  const Mesh far = surface_mesh(s, front_orthographic(40), vp), near = surface_mesh(s, front_orthographic(2.5), vp);
  EXPECT_GT(near.positions.size(), far.positions.size());
  EXPECT_EQ(near.object_id, 4);
  EXPECT_EQ(near.color.a, 0.5f) << "the mesh keeps the surface's look";
  EXPECT_TRUE(near.convex);
  for (const Vec3& p : near.positions) EXPECT_NEAR(p.norm(), 1.0, 1e-12);
}

TEST(ViewTessellation, TheDepthRangeHoldsTheTessellatedSurfacesAndArcs) {
  Panel p;
  p.viewport = Viewport{0, 0, 400, 400};
  p.camera = front_orthographic(4);
  Surface s;
  s.center = Vec3(0, 0, -3);  // the far side of the sphere at depth 5 + 3 + 1 = 9
  p.surfaces.push_back(s);
  Arc a;
  a.center = Vec3(0, 0, 4);  // nearest at depth 1
  a.axis = Vec3::UnitX();
  a.from = Vec3::UnitY();
  a.radius = 0.5;
  a.angle = 1;
  p.arcs.push_back(a);
  const ViewGeometry g = tessellate_for_view(p, 1.0);
  ASSERT_EQ(g.surfaces.size(), 1u);
  ASSERT_EQ(g.arcs.size(), 1u);
  EXPECT_LE(g.depth.near, 1.0);
  EXPECT_GE(g.depth.far, 9.0);
}

TEST(Tessellate, ParallelogramCorners) {
  const Mesh m = parallelogram(Vec3(1, 0, 0), Vec3(1, 0, 0), Vec3(0, 2, 0));
  ASSERT_EQ(m.positions.size(), 4u);
  EXPECT_EQ(m.positions[2], Vec3(2, 2, 0));
  EXPECT_EQ(m.normals[0], Vec3(0, 0, 1));
}

TEST(Camera, TargetProjectsToTheViewportCentre) {
  Camera c;
  c.eye = Vec3(4, -6, 3);
  c.target = Vec3(0.5, 0.2, 0.1);
  const Viewport vp{100, 50, 800, 600};
  const ViewTransform vt = make_view_transform(c, vp, 0.1, 100);
  const Vec3 p = vt.world_to_pixel(c.target);
  EXPECT_NEAR(p.x(), 500, 1e-9);
  EXPECT_NEAR(p.y(), 350, 1e-9);
  // Up in the world is up on screen (smaller pixel y).
  EXPECT_LT(vt.world_to_pixel(c.target + Vec3(0, 0, 0.1)).y(), p.y());
  // Depth grows away from the eye.
  EXPECT_LT(vt.world_to_pixel(c.target + 0.1 * (c.eye - c.target)).z(), p.z());
}

TEST(Camera, PixelsPerUnitMatchesProjection) {
  Camera c;
  c.eye = Vec3(0, -5, 0);
  c.target = Vec3::Zero();
  c.fov_y_deg = 40;
  const ViewTransform vt = make_view_transform(c, Viewport{0, 0, 640, 480}, 0.1, 100);
  const double ppu = vt.pixels_per_unit_at(c, Vec3::Zero());
  const double measured = (vt.world_to_pixel(Vec3(0, 0, 0.01)) - vt.world_to_pixel(Vec3::Zero())).norm() / 0.01;
  EXPECT_NEAR(ppu, measured, 1e-6 * ppu);
}


}  // namespace
}  // namespace geofig::draw

namespace geofig::draw {
namespace {

// The view-dependent tessellation (view_tessellation.h): cone arrows and
// outlines as every back end gets them.
TEST(ViewTessellation, AConeArrowEndsAtItsTipAndIsSizedOnScreen) {
  Panel p;
  p.viewport = Viewport{0, 0, 400, 300};
  p.camera.eye = Vec3(0, -8, 0);
  p.camera.target = Vec3(0, 0, 0);
  Arrow a;
  a.head = ArrowHead::cone;
  a.from = Vec3(-1, 0, 0);
  a.to = Vec3(1, 0, 0);
  a.object_id = 5;
  p.arrows = {a};
  const ViewGeometry one = tessellate_for_view(p, 1.0), two = tessellate_for_view(p, 2.0);
  ASSERT_EQ(one.arrow_meshes.size(), 1u);
  const Mesh& m = one.arrow_meshes[0];
  EXPECT_EQ(m.object_id, 5);
  double tip = -1e9;
  for (const Vec3& q : m.positions) tip = std::max(tip, q.x());
  EXPECT_NEAR(tip, 1.0, 1e-12) << "the tip is exactly at `to`";
  // Twice the pixels per point: the head, sized in points, is twice as wide in the world.
  auto head_radius = [](const Mesh& mesh) {
    double r = 0;
    for (const Vec3& q : mesh.positions) r = std::max(r, std::hypot(q.y(), q.z()));
    return r;
  };
  EXPECT_NEAR(head_radius(two.arrow_meshes[0]), 2 * head_radius(m), 1e-9);
}

TEST(ViewTessellation, OutlinesFollowTheCamera) {
  Panel p;
  p.viewport = Viewport{0, 0, 400, 300};
  Mesh c = cylinder(Vec3(0, 0, -1), Vec3(0, 0, 1), 1.0, 32, true);
  c.outline = true;
  c.object_id = 9;
  p.meshes = {c};
  p.camera.eye = Vec3(0, -8, 0);
  p.camera.up = Vec3(0, 0, 1);
  const ViewGeometry side = tessellate_for_view(p, 1.0);
  ASSERT_FALSE(side.outlines.empty());
  for (const auto& l : side.outlines) EXPECT_EQ(l.object_id, 9);
  // From the side the silhouette is two lines along the axis, near x = +-1.
  bool left = false, right = false;
  for (const auto& l : side.outlines) {
    for (const Vec3& q : l.points) {
      left |= q.x() < -0.99;
      right |= q.x() > 0.99;
    }
  }
  EXPECT_TRUE(left && right);
  // Seen from the side, the silhouette runs along the axis, from rim to rim;
  // seen along the axis there is none: only the rims (creases) remain.
  auto any_between_rims = [](const ViewGeometry& g) {
    for (const auto& l : g.outlines) {
      for (size_t i = 1; i < l.points.size(); ++i) {
        if (std::abs(l.points[i].z() - l.points[i - 1].z()) > 1.0) return true;
      }
    }
    return false;
  };
  EXPECT_TRUE(any_between_rims(side));
  p.camera.eye = Vec3(0, 0, 8);
  p.camera.up = Vec3(0, 1, 0);
  const ViewGeometry along = tessellate_for_view(p, 1.0);
  ASSERT_FALSE(along.outlines.empty());
  EXPECT_FALSE(any_between_rims(along));
}


// An arrowhead on a curve: no ink of the stroke outside the head's silhouette
// near the tip, on arcs of small and of large radius on screen (a straight
// shaft along the tangent would show beside the arc as a spur).
TEST(ViewTessellation, ACurvesHeadCoversTheEndOfItsStroke) {
  const double px_per_pt = 300.0 / 72;
  for (double radius : {0.18, 0.5, 3.0}) {  // 36, 100 and 600 px on screen
    Panel p;
    p.viewport = Viewport{0, 0, 800, 800};
    p.camera = front_orthographic(4);
    Arc a;
    a.radius = radius;
    a.angle = std::min(1.2 / radius, 2.5);  // at most 1.2 units long, less than a turn
    a.segments = 256;
    a.width_pt = 0.8f;
    a.head = CurveHead{true, 7.5f, 4.8f};
    p.arcs.push_back(a);
    const ViewGeometry g = tessellate_for_view(p, px_per_pt);
    ASSERT_EQ(g.heads.size(), 1u);
    const Arrow& h = g.heads[0];
    EXPECT_TRUE(h.head_only);
    const Vec2 tip = g.view.world_to_pixel(h.to).head<2>(), base = g.view.world_to_pixel(h.from).head<2>();
    const double len = (tip - base).norm(), head_px = 7.5 * px_per_pt;
    EXPECT_NEAR(len, head_px, 0.05 * head_px) << "the head spans its own length of the curve";
    const Vec2 d = (tip - base) / len, n(-d.y(), d.x());
    const double half_base = 0.5 * 4.8 * px_per_pt * std::min(1.0, len / head_px);
    // Every point of the stroke within the head's reach lies inside the head, clear of its sides by
    // the stroke's half width.
    const double half_stroke = 0.5 * 0.8 * px_per_pt;
    const auto& stroke = g.arcs[0].points;
    int near_tip = 0;
    for (const Vec3& q3 : stroke) {
      const Vec2 q = g.view.world_to_pixel(q3).head<2>();
      const double along = (q - base).dot(d);  // 0 at the base, len at the tip
      if (along < 0) continue;
      ++near_tip;
      const double across = std::abs((q - base).dot(n));
      const double half_width_here = half_base * (1 - along / len);
      EXPECT_LE(across + half_stroke, half_width_here + 0.25) << "radius " << radius << ", " << along << " px along the head";
    }
    EXPECT_GT(near_tip, 0) << "the stroke runs under the head";
    EXPECT_LT((g.view.world_to_pixel(stroke.back()).head<2>() - tip).norm(), 0.6 * len) << "and ends under it";
  }
}


// Heads inside a curve: the tip of each at its fraction of the curve's length
// in the world, pointing the way the curve runs, one head length long on
// screen; the stroke is left whole under them (closed polylines count their
// closing side).
TEST(ViewTessellation, HeadsAtFractionsStandWhereTheirLengthSays) {
  const double px_per_pt = 300.0 / 72;
  Panel p;
  p.viewport = Viewport{0, 0, 800, 800};
  p.camera = front_orthographic(4);
  Polyline l;
  l.points = {Vec3(-1, 0, 0), Vec3(0, 0, 0), Vec3(0, 1, 0)};  // 2 long: halfway is the corner, 3/4 at (0, 0.5)
  l.head = CurveHead{false, 7.5f, 4.8f, {0.25, 0.5, 0.75}};
  p.polylines.push_back(l);
  Polyline square;
  square.points = {Vec3(1, 0, 0), Vec3(1.5, 0, 0), Vec3(1.5, 0.5, 0), Vec3(1, 0.5, 0)};
  square.closed = true;
  square.head = CurveHead{false, 7.5f, 4.8f, {0.875}};  // halfway along the closing side
  p.polylines.push_back(square);
  const ViewGeometry g = tessellate_for_view(p, px_per_pt);
  ASSERT_EQ(g.heads.size(), 4u);
  EXPECT_LT((g.heads[0].to - Vec3(-0.5, 0, 0)).norm(), 1e-12);
  EXPECT_LT((g.heads[1].to - Vec3(0, 0, 0)).norm(), 1e-12);
  EXPECT_LT((g.heads[2].to - Vec3(0, 0.5, 0)).norm(), 1e-12);
  EXPECT_LT((g.heads[3].to - Vec3(1, 0.25, 0)).norm(), 1e-12);
  EXPECT_GT(g.heads[0].to.x(), g.heads[0].from.x()) << "pointing along the curve";
  EXPECT_GT(g.heads[2].to.y(), g.heads[2].from.y());
  EXPECT_LT(g.heads[3].to.y(), g.heads[3].from.y()) << "down the closing side, back to the start";
  for (const Arrow& h : g.heads) {
    EXPECT_TRUE(h.head_only);
    const double len = (g.view.world_to_pixel(h.to) - g.view.world_to_pixel(h.from)).head<2>().norm();
    EXPECT_NEAR(len, 7.5 * px_per_pt, 0.01);
  }
  ASSERT_EQ(g.headed.size(), 2u);
  EXPECT_EQ(g.headed[0].points.size(), 3u) << "the stroke is whole";
  const LineArt art = line_art(p, g);
  EXPECT_EQ(art.strokes.size(), 2u) << "each polyline drawn once, as tessellated";
}

}  // namespace
}  // namespace geofig::draw
