// Where a line passes from seen to hidden its hidden dash pattern starts and
// ends cleanly (draw/dash_switch.h): no sliver of a dash or of a gap at the
// switch, in the PNG and in the rasterised PDF alike.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <vector>

#include "draw/draw_list.h"
#include "draw/look.h"
#include "draw/seen_figure.h"
#include "draw/tessellate.h"
#include "golden/image.h"
#include "pdf_raster.h"
#include "render/renderer.h"

namespace geofig::vector {
namespace {

using draw::Vec2;
using draw::Vec3;

constexpr double kDpi = 300;

// An opaque light ball at the origin seen from the front, and horizontal
// lines behind it, dashed where hidden, each starting a little farther left
// so that the dash pattern's phase at the silhouette sweeps a whole period.
// With `lines` false, the ball alone; with `own_dash`, the lines dashed
// where seen too (3 pt on, 2 off), the hidden dash replacing it behind.
constexpr float kOwnOnPt = 3, kOwnOffPt = 2;
draw::DrawList lines_behind_a_ball(bool lines, bool own_dash = false) {
  draw::DrawList list;
  list.width_px = 840;
  list.height_px = 600;
  list.dpi = kDpi;
  draw::Camera c;
  c.eye = Vec3(0, -8, 0);
  c.target = Vec3::Zero();
  c.up = Vec3(0, 0, 1);
  c.fov_y_deg = 24;
  list.panels.push_back(draw::full_image_panel(list, c));
  draw::Panel& p = list.panels[0];
  p.meshes = {draw::sphere(Vec3::Zero(), 1, 96)};
  p.meshes[0].color = draw::Rgba{0.92f, 0.92f, 0.92f, 1};
  p.meshes[0].shading = draw::Shading::unlit;
  if (!lines) return list;
  for (int k = 0; k < 12; ++k) {
    draw::Polyline l;
    const double z = -0.77 + 0.14 * k;
    l.points = {Vec3(-1.9 - 0.0137 * k, 0.6, z), Vec3(1.9, 0.6, z)};
    l.width_pt = 1;
    l.hidden = draw::HiddenStyle::dashed;
    if (own_dash) l.dash = {kOwnOnPt, kOwnOffPt};
    p.polylines.push_back(l);
  }
  return list;
}

// Along each line's centre, from a fifth of a dash inside its start to as
// far from its end, ink where the figure differs from the ball alone; the
// shortest run of ink or of paper, in pixels, that does not touch either end.
double shortest_inner_run(const golden::Pixels& img, const golden::Pixels& bare, const draw::DrawList& list) {
  const draw::SeenFigure seen = draw::see_figure(list);
  double shortest = 1e9;
  for (const draw::Polyline& l : list.panels[0].polylines) {
    const Vec2 a = seen.views[0].view.world_to_pixel(l.points[0]).head<2>();
    const Vec2 b = seen.views[0].view.world_to_pixel(l.points[1]).head<2>();
    const double length = (b - a).norm(), step = 0.25;
    std::vector<bool> ink;
    for (double s = 2; s <= length - 2; s += step) {
      const Vec2 q = a + (b - a) * (s / length);
      const size_t i = (size_t(std::floor(q.y())) * size_t(img.width) + size_t(std::floor(q.x()))) * 4;
      int diff = 0;
      for (int ch = 0; ch < 3; ++ch) diff = std::max(diff, std::abs(int(img.rgba[i + ch]) - int(bare.rgba[i + ch])));
      ink.push_back(diff > 110);
    }
    size_t start = 0;
    for (size_t i = 1; i <= ink.size(); ++i) {
      if (i < ink.size() && ink[i] == ink[start]) continue;
      if (start > 0 && i < ink.size()) shortest = std::min(shortest, double(i - start) * step);
      start = i;
    }
  }
  return shortest;
}

// Half the shortest dash or gap of the hidden dash (and of the lines' own,
// with `own_dash`), less a pixel for the anti-aliased ends read at one
// threshold.
double half_a_dash_px(bool own_dash = false) {
  const std::vector<double> dash = draw::look::hidden_dash_px(kDpi / 72.0);
  double shortest = std::min(dash[0], dash[1]);
  if (own_dash) shortest = std::min(shortest, std::min(kOwnOnPt, kOwnOffPt) * kDpi / 72.0);
  return 0.5 * shortest - 1.0;
}

// The shortest inner run along the lines, in the PNG and the rasterised PDF,
// is at least half a dash.
void expect_no_sliver(bool own_dash) {
  render::Renderer renderer(render::Backend::osmesa);
  const draw::DrawList list = lines_behind_a_ball(true, own_dash), bare = lines_behind_a_ball(false);
  const render::Image png = renderer.render(list).image, bare_png = renderer.render(bare).image;
  EXPECT_GE(shortest_inner_run(golden::Pixels{png.width, png.height, png.rgba},
                               golden::Pixels{bare_png.width, bare_png.height, bare_png.rgba}, list),
            half_a_dash_px(own_dash))
      << "PNG";
  const auto pdf = pdf_raster(list, renderer);
  if (!pdf) GTEST_SKIP() << "pdftocairo (poppler-utils) is not installed";
  const auto bare_pdf = pdf_raster(bare, renderer);
  ASSERT_TRUE(bare_pdf);
  EXPECT_GE(shortest_inner_run(*pdf, *bare_pdf, list), half_a_dash_px(own_dash)) << "PDF";
}

// The pattern's phase running on along the path left slivers of 1 px at the
// silhouette in both (half a gap is 3.75 px here); now 5 px at the least.
TEST(DashSwitch, AHiddenLineLeavesNoSliverAtABallsSilhouetteInPngAndPdf) { expect_no_sliver(false); }

// A line dashed where seen left a stub of its own dash at the silhouette
// where the hidden dash took over (1 px); now neither pattern leaves one.
TEST(DashSwitch, ADashedLineLeavesNoStubOfItsOwnDashAtTheSilhouetteInPngAndPdf) { expect_no_sliver(true); }

}  // namespace
}  // namespace geofig::vector
