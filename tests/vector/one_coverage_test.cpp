// An item composites once, in the PNG and in the rasterised PDF alike: its
// own pieces (a shaft under its head, a path's segments at every joint) never
// add up darker, at an opacity below 1 all over their overlap and at full
// opacity along their anti-aliased edges (render/ink_stages.h). Two items
// that cross are still two objects, and ink of another item drawn between
// an item's pieces in painter's order stays between them.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <string>

#include "draw/draw_list.h"
#include "golden/image.h"
#include "render/renderer.h"
#include "pdf_raster.h"

namespace geofig::vector {
namespace {

using draw::Vec3;

constexpr draw::Rgba kFaint{0, 0, 0, 0.3f};

// Seen straight down, orthographic: world x, y are the image's right and up,
// 100 px per unit at 150 dpi in a 320 x 240 image.
draw::DrawList seen_from_above() {
  draw::DrawList list;
  list.width_px = 320;
  list.height_px = 240;
  list.dpi = 150;
  draw::Camera c;
  c.projection = draw::Projection::orthographic;
  c.eye = Vec3(0, 0, 10);
  c.target = Vec3::Zero();
  c.up = Vec3(0, 1, 0);
  c.ortho_height = 2.4;
  list.panels.push_back(draw::full_image_panel(list, c));
  return list;
}

draw::Polyline stroke(std::vector<Vec3> points, const draw::Rgba& color, int object_id, float width_pt = 3) {
  draw::Polyline l;
  l.points = std::move(points);
  l.width_pt = width_pt;
  l.color = color;
  l.object_id = object_id;
  return l;
}

// A faint arrow whose shaft runs on under its head.
draw::DrawList faint_arrow() {
  draw::DrawList list = seen_from_above();
  draw::Arrow a;  // the head's default width, its length longer
  a.from = Vec3(-1.2, -0.6, 0);
  a.to = Vec3(0.9, 0.7, 0);
  a.shaft_width_pt = 3;
  a.head_length_pt = 12;
  a.color = kFaint;
  list.panels[0].arrows.push_back(a);
  return list;
}

// A faint zig-zag: three sharp joints where its segments' round ends overlap.
draw::DrawList faint_zigzag() {
  draw::DrawList list = seen_from_above();
  list.panels[0].polylines.push_back(
      stroke({Vec3(-1.3, -0.8, 0), Vec3(-0.6, 0.8, 0), Vec3(0.1, -0.8, 0), Vec3(0.8, 0.8, 0), Vec3(1.3, -0.5, 0)}, kFaint, 1));
  return list;
}

// Two faint items that cross: two objects, darker where they cross.
draw::DrawList two_faint_items() {
  draw::DrawList list = seen_from_above();
  list.panels[0].polylines.push_back(stroke({Vec3(-1, -0.8, 0), Vec3(1, 0.8, 0)}, kFaint, 1));
  list.panels[0].polylines.push_back(stroke({Vec3(-1, 0.8, 0), Vec3(1, -0.8, 0)}, kFaint, 2));
  return list;
}

// An opaque stroke across the image at a slant, as one segment or cut into
// `segments` collinear ones: a curve's samples joined, without the turns.
draw::DrawList slanted_stroke(int segments) {
  draw::DrawList list = seen_from_above();
  const Vec3 a(-1.4, -0.5, 0), b(1.4, 0.37, 0);
  std::vector<Vec3> points;
  for (int i = 0; i <= segments; ++i) points.push_back(a + (b - a) * (double(i) / segments));
  list.panels[0].polylines.push_back(stroke(points, {0.1f, 0.2f, 0.6f, 1}, 1, 2));
  return list;
}

int darkest(const std::vector<uint8_t>& rgba) {
  int lo = 255;
  for (size_t k = 0; k < rgba.size(); k += 4) lo = std::min(lo, int(rgba[k]));
  return lo;
}

// How much darker `b` is than `a` at most, in any channel.
int most_darker(const std::vector<uint8_t>& a, const std::vector<uint8_t>& b) {
  int d = 0;
  for (size_t k = 0; k < std::min(a.size(), b.size()); ++k) d = std::max(d, int(a[k]) - int(b[k]));
  return d;
}

// The PNG's pixels and, where pdftocairo is installed, the PDF's, by name.
std::vector<std::pair<std::string, std::vector<uint8_t>>> both(const draw::DrawList& list, render::Renderer& renderer) {
  std::vector<std::pair<std::string, std::vector<uint8_t>>> out{{"PNG", renderer.render(list).image.rgba}};
  if (const auto pdf = pdf_raster(list, renderer)) out.push_back({"PDF", pdf->rgba});
  else std::printf("PDF not checked: pdftocairo (poppler-utils) is not installed\n");
  return out;
}

// Faint black ink at opacity 0.3 once over white is 255 * 0.7, about 178;
// twice, about 125.
TEST(OneCoverage, AFaintArrowIsNoDarkerWhereItsShaftRunsUnderItsHead) {
  render::Renderer renderer(render::Backend::osmesa);
  for (const auto& [name, rgba] : both(faint_arrow(), renderer)) {
    EXPECT_GE(darkest(rgba), 175) << name << ": darker where the shaft meets the head";
    EXPECT_LE(darkest(rgba), 181) << name << ": the arrow is drawn at its opacity";
  }
}

TEST(OneCoverage, AFaintPolylineIsNoDarkerAtItsJoints) {
  render::Renderer renderer(render::Backend::osmesa);
  for (const auto& [name, rgba] : both(faint_zigzag(), renderer)) {
    EXPECT_GE(darkest(rgba), 175) << name << ": darker at a joint";
    EXPECT_LE(darkest(rgba), 181) << name << ": the polyline is drawn at its opacity";
  }
}

TEST(OneCoverage, TwoFaintItemsThatCrossAreDarkerWhereTheyCross) {
  render::Renderer renderer(render::Backend::osmesa);
  for (const auto& [name, rgba] : both(two_faint_items(), renderer))
    EXPECT_LE(darkest(rgba), 135) << name << ": two items were merged into one";
}

TEST(OneCoverage, AnOpaqueStrokeCutIntoSegmentsHasTheEdgesOfOneSegment) {
  render::Renderer renderer(render::Backend::osmesa);
  const auto one = both(slanted_stroke(1), renderer);
  const auto cut = both(slanted_stroke(40), renderer);
  ASSERT_EQ(one.size(), cut.size());
  // Laid down twice, an edge pixel of half coverage would be 3/4 covered:
  // about 60 levels darker. poppler draws a round join as a polygon, a few
  // levels off the one segment's edge.
  for (size_t i = 0; i < one.size(); ++i)
    EXPECT_LE(most_darker(one[i].second, cut[i].second), one[i].first == "PNG" ? 3 : 16)
        << one[i].first << ": the anti-aliased edges add up where two segments meet";
}

// Painter's order: a faint item's far polyline, then an opaque red line
// nearer than it, then the item's near polyline crossing the red line. The
// near one stays over the red line: it may not join the far one in the
// scratch target past the line it meets.
TEST(OneCoverage, AnItemsPiecesKeepThePaintersOrderOfInkBetweenThem) {
  draw::DrawList list = seen_from_above();
  draw::Panel& p = list.panels[0];
  p.polylines.push_back(stroke({Vec3(-1, -0.5, 0), Vec3(-0.6, -0.5, 0), Vec3(-0.3, -0.5, 0)}, kFaint, 1));
  p.polylines.push_back(stroke({Vec3(0.5, -0.8, 0.1), Vec3(0.5, 0.8, 0.1)}, {1, 0, 0, 1}, 2));
  p.polylines.push_back(stroke({Vec3(0.1, 0, 0.2), Vec3(0.3, 0, 0.2), Vec3(0.9, 0, 0.2)}, kFaint, 1));
  render::Renderer renderer(render::Backend::osmesa);
  const render::Image img = renderer.render(list).image;
  const uint8_t* c = &img.rgba[(size_t(120) * size_t(img.width) + size_t(210)) * 4];  // world (0.5, 0)
  EXPECT_NEAR(int(c[0]), 178, 6) << "the near faint segment went under the red line";
  EXPECT_LE(int(c[1]), 6);
}

}  // namespace
}  // namespace geofig::vector
