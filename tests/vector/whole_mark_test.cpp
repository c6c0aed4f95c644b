// A right-angle mark is one thing and is drawn in one style (draw/whole_mark.h):
// hidden all over when most of it is hidden, seen all over otherwise, with
// what stands in front of it still covering it — in the PNG and in the
// rasterised PDF alike. Each test fails under one of the other rules tried:
// decided along its centre line (a mark through a plane half dashed) and
// decided at its square's centre (a mark in plain view dashed all over
// because a thin thing passes in front of its centre).
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <string>

#include "draw/seen_figure.h"
#include "golden/image.h"
#include "render/renderer.h"
#include "scene_raster.h"

namespace geofig::vector {
namespace {

using draw::Vec2;
using draw::Vec3;

// The share of the samples along the mark's legs (every quarter pixel, 4 px
// clear of its corners) inked, counted in the groups `group` puts each
// sample's world point in (-1: not counted).
template <int Groups>
std::array<double, Groups> inked_shares(const golden::Pixels& img, const golden::Pixels& bare, const draw::DrawList& list,
                                        const std::function<int(const Vec3&, const Vec2&)>& group) {
  const draw::SeenFigure seen = draw::see_figure(list);
  const draw::ViewTransform& view = seen.views[0].view;
  const draw::Polyline& mark = list.panels[0].polylines.at(0);
  std::array<int, Groups> all{}, hit{};
  for (size_t k = 1; k < mark.points.size(); ++k) {
    const Vec3 a = mark.points[k - 1], b = mark.points[k];
    const Vec2 pa = view.world_to_pixel(a).head<2>(), pb = view.world_to_pixel(b).head<2>();
    const double len = (pb - pa).norm();
    for (double s = 4; s <= len - 4; s += 0.25) {
      const Vec3 w = a + (s / len) * (b - a);
      const Vec2 q = view.world_to_pixel(w).head<2>();
      const int g = group(w, q);
      if (g < 0) continue;
      ++all[size_t(g)];
      hit[size_t(g)] += inked(img, bare, q);
    }
  }
  std::array<double, Groups> share{};
  for (int g = 0; g < Groups; ++g) {
    EXPECT_GT(all[size_t(g)], 20) << "group " << g;
    share[size_t(g)] = double(hit[size_t(g)]) / std::max(all[size_t(g)], 1);
  }
  return share;
}

// A right-angle mark standing through a horizontal plane: the top of one leg
// above it, the rest below (that leg's end 0.1 above, the square 0.4 across),
// the plane opaque or glass (the mark `hidden_behind: all` there). Most of it
// is hidden, so all of it is dashed: the part above the plane as the rest,
// not solid beside a dashed remainder. Decided along its centre line, the part
// above was inked throughout and the part below only in the hidden dash's share.
TEST(WholeMark, ARightAngleMarkThroughAPlaneIsOneStyle) {
  render::Renderer renderer(render::Backend::osmesa);
  for (const double opacity : {1.0, 0.3}) {
    const draw::DrawList list = scene_list(
        "figure: {size: [600, 450], dpi: 300}\n"
        "camera: {elevation: 25, azimuth: -60, target: [0.2, 0, -0.1], distance: 3, fov: 28}\n"
        "draw:\n"
        "  - {right_angle: {between: [[1, 0, 0], [0, 0, -1]], size: 0.4}, at: [0, 0, 0.1]" +
        std::string(opacity < 1 ? ", hidden_behind: all" : "") +
        "}\n"
        "  - {plane: {span: [[3, 0, 0], [0, 3, 0]]}, at: [0, 0, 0], centered: true, opacity: " +
        std::to_string(opacity) + "}\n");
    ASSERT_EQ(list.panels[0].polylines.size(), 1u);
    ASSERT_TRUE(list.panels[0].polylines[0].whole);
    const auto above_or_below = [](const Vec3& w, const Vec2&) { return std::abs(w.z()) < 0.04 ? -1 : (w.z() > 0 ? 0 : 1); };
    for (const Rendered& r : render_with_and_without_line(list, renderer)) {
      const auto [above, below] = inked_shares<2>(r.with, r.bare, list, above_or_below);
      const std::string what = r.format + ", plane opacity " + std::to_string(opacity);
      EXPECT_LT(above, 0.85) << what;  // dashed, not inked throughout
      EXPECT_LT(below, 0.85) << what;
      EXPECT_GT(above, 0.2) << what;   // but drawn
      EXPECT_NEAR(above, below, 0.2) << what;
    }
  }
}

// A right-angle mark in plain view, one small opaque ball standing in front
// of its square's centre and another in front of the middle of one leg. Most
// of the mark is seen, so it is solid all along; the ball in front of the leg
// covers it there (no ink over the ball, neither solid nor dashed). Decided at
// its centre, which the first ball hides, the mark was dashed all over.
TEST(WholeMark, AMarkMostlyInViewIsSolidAndCoveredWhereSomethingIsInFront) {
  render::Renderer renderer(render::Backend::osmesa);
  const std::string head =
      "figure: {size: [600, 450], dpi: 300}\n"
      "camera: {elevation: 35, azimuth: -60, target: [0.2, 0.2, 0], distance: 3, fov: 28}\n"
      "draw:\n"
      "  - {right_angle: {between: [[1, 0, 0], [0, 1, 0]], size: 0.4}, at: [0, 0, 0]}\n";
  const Vec3 eye = scene_list(head).panels[0].camera.eye;
  const double radius = 0.025;
  // A ball halfway from `p` to the eye: it stands in front of `p`.
  const auto ball_before = [&](const Vec3& p) {
    const Vec3 c = p + 0.5 * (eye - p);
    return "  - {sphere: {center: " + yaml_point(c) + ", radius: " + std::to_string(radius) + "}, opacity: 1}\n";
  };
  const Vec3 centre(0.2, 0.2, 0), leg_middle(0.4, 0.2, 0);
  const draw::DrawList list = scene_list(head + ball_before(centre) + ball_before(leg_middle));
  ASSERT_EQ(list.panels[0].polylines.size(), 1u);
  const draw::ViewTransform view = draw::see_figure(list).views[0].view;
  const Vec2 leg_ball = view.world_to_pixel(leg_middle + 0.5 * (eye - leg_middle)).head<2>();
  const Vec2 leg_ball_rim = view.world_to_pixel(leg_middle + 0.5 * (eye - leg_middle) + Vec3(0, 0, radius)).head<2>();
  const double ball_px = (leg_ball_rim - leg_ball).norm();
  ASSERT_GT(ball_px, 6);
  // 0: the mark clear of the leg's ball; 1: well inside the ball's disc.
  const auto clear_or_covered = [&](const Vec3&, const Vec2& q) {
    const double d = (q - leg_ball).norm();
    return d > ball_px + 4 ? 0 : (d < ball_px - 3 ? 1 : -1);
  };
  for (const Rendered& r : render_with_and_without_line(list, renderer)) {
    const auto [clear, covered] = inked_shares<2>(r.with, r.bare, list, clear_or_covered);
    EXPECT_GT(clear, 0.97) << r.format << ": solid, not dashed";
    EXPECT_LT(covered, 0.03) << r.format << ": covered by the ball in front of it";
  }
}

}  // namespace
}  // namespace geofig::vector
