// Vector output against the PNG on the same renderer (llvmpipe): hidden runs
// switch where the PNG's ink stops, identical bytes for identical figures, a
// page of the figure's physical size, labels as outlines.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <regex>
#include <string>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <unistd.h>

#include "draw/primitive_sheet.h"
#include "draw/tessellate.h"
#include "draw/view_tessellation.h"
#include "golden/compare.h"
#include "golden/image.h"
#include "draw/look.h"
#include "draw/screen_ink.h"
#include "figure/label_sheet.h"
#include "figure/typeset_label.h"
#include "render/renderer.h"
#include "vector/ink_pieces.h"
#include "vector/vector_figure.h"
#include "pdf_raster.h"

namespace geofig::vector {
namespace {

using draw::Vec2;
using draw::Vec3;

// The primitive sheet's panel (b) with only its opaque sphere and the line
// through it (drawn `hide` behind the sphere, so the PNG's ink stops exactly
// where the line goes behind it).
draw::DrawList line_through_sphere() {
  draw::DrawList sheet = draw::primitive_sheet();
  draw::DrawList list = sheet;
  draw::Panel& p = list.panels[1];
  const draw::Panel& s = sheet.panels[1];
  p.meshes = {s.meshes[0]};
  p.polylines = {s.polylines[0]};
  p.polylines[0].hidden = draw::HiddenStyle::hide;
  p.surfaces.clear();
  p.arcs.clear();
  p.arrows.clear();
  p.points.clear();
  p.labels.clear();
  list.panels.erase(list.panels.begin());
  return list;
}

// Along the projected line, the arc lengths (pixels from its start) where the
// PNG's ink starts and stops: where a pixel on the line turns from paper to
// dark ink or back, scanned from 10 px before its start to 10 px past its end.
std::vector<double> ink_switches(const render::Image& img, const Vec2& a, const Vec2& b) {
  std::vector<double> out;
  const double len = (b - a).norm();
  bool inked = false;
  for (double s = -10; s <= len + 10; s += 0.125) {
    const Vec2 p = a + (b - a) * (s / len);
    const int x = int(std::floor(p.x())), y = int(std::floor(p.y()));
    if (x < 0 || y < 0 || x >= img.width || y >= img.height) continue;
    const bool dark = img.pixel(x, y)[0] < 100;
    if (dark != inked) out.push_back(s);
    inked = dark;
  }
  return out;
}

TEST(VectorFigure, AHiddenLineSwitchesWithinAPixelOfWhereThePngsInkStops) {
  const draw::DrawList list = line_through_sphere();
  render::Renderer renderer(render::Backend::osmesa);
  const render::Image png = renderer.render(list).image;
  const draw::SeenFigure figure = draw::see_figure(list);
  const render::SurfaceLayers layers = renderer.render_surface_layers(figure);
  const draw::Panel& panel = list.panels[0];
  const double px_per_pt = draw::points_to_pixels(1.0, list.dpi);
  const draw::ViewGeometry& seen = figure.views[0];
  const auto pieces = ink_pieces(panel, seen, DepthOracle(layers.panels[0]), px_per_pt);
  // Hidden runs are left out (`hide`): the pieces are the visible runs.
  std::vector<double> vector_switches;
  const Vec2 a = seen.view.world_to_pixel(panel.polylines[0].points[0]).head<2>();
  const Vec2 b = seen.view.world_to_pixel(panel.polylines[0].points[1]).head<2>();
  for (const Piece& p : pieces) {
    const auto* run = std::get_if<StrokeRun>(&p.shape);
    ASSERT_NE(run, nullptr);
    EXPECT_EQ(p.pass, 0) << "in front, and the panel has no translucent layer";
    vector_switches.push_back((run->points.front() - a).norm());
    vector_switches.push_back((run->points.back() - a).norm());
  }
  ASSERT_EQ(vector_switches.size(), 4u) << "the line is seen on both sides of the sphere";
  // The PNG's dark pixels start half a stroke width (a round cap) before the
  // line's own ends; the inner switches are what is compared.
  const std::vector<double> png_switches = ink_switches(png, a, b);
  ASSERT_EQ(png_switches.size(), 4u);
  for (int i : {1, 2}) EXPECT_NEAR(vector_switches[size_t(i)], png_switches[size_t(i)], 1.0) << "switch " << i;
}

// A dash-dot line (6 pt on, 2 off, 1 on, 2 off) whose middle is hidden,
// dashed: behind an opaque sphere, or (with hidden_behind: all) behind glass.
draw::DrawList dash_dot_hidden(bool behind_glass) {
  draw::DrawList list = line_through_sphere();
  draw::Panel& p = list.panels[0];
  draw::Polyline& line = p.polylines[0];
  line.hidden = draw::HiddenStyle::dashed;
  line.dash = {6, 2, 1, 2};
  line.width_pt = 1.2f;
  if (behind_glass) {
    p.meshes[0].color.a = 0.35f;  // the sphere as glass
    line.hidden_behind_translucent = true;
  }
  return list;
}

// PNG and PDF agree on how a dashed line looks where it is hidden: the hidden
// dash replaces the line's own (draw/look.h) in both. Were the PNG to multiply
// the two patterns, hundreds of pixels along the hidden run would differ.
TEST(VectorFigure, ADashedLineLooksTheSameInPngAndPdfWhereItIsHidden) {
  for (const bool glass : {false, true}) {
    const draw::DrawList list = dash_dot_hidden(glass);
    render::Renderer renderer(render::Backend::osmesa);
    const render::Image png = renderer.render(list).image;
    const auto pdf = pdf_raster(list, renderer);
    if (!pdf) GTEST_SKIP() << "pdftocairo (poppler-utils) is not installed";
    const golden::Comparison c =
        golden::compare(*pdf, golden::Pixels{png.width, png.height, png.rgba}, golden::vector_thresholds({}));
    ASSERT_TRUE(c.size_matches);
    // 1 real pixel each; the patterns multiplied gave 97 and 81.
    EXPECT_LE(c.real, 16) << (glass ? "behind glass" : "behind the opaque sphere");
  }
}

// A figure of w x h px at 150 dpi, one panel seen from `eye` towards the
// origin, 30 degrees high.
draw::DrawList one_panel(int w, int h, const Vec3& eye, const Vec3& up) {
  draw::DrawList list;
  list.width_px = w;
  list.height_px = h;
  list.dpi = 150;
  draw::Camera c;
  c.eye = eye;
  c.target = Vec3::Zero();
  c.up = up;
  c.fov_y_deg = 30;
  list.panels.push_back(draw::full_image_panel(list, c));
  return list;
}

// A dot lying on a tilted glass plane, seen at a slant: the plane's depth
// changes across the dot, which must not cut it in two tones.
draw::DrawList dot_on_tilted_glass() {
  draw::DrawList list = one_panel(300, 240, Vec3(3, -4, 2.5), Vec3(0, 0, 1));
  draw::Mesh glass = draw::parallelogram(Vec3(-1, -1, -0.4), Vec3(2, 0, 0.8), Vec3(0, 2, 0));
  glass.color = draw::Rgba{0.43f, 0.66f, 0.86f, 0.35f};
  glass.shading = draw::Shading::unlit;
  list.panels[0].meshes.push_back(glass);
  draw::Point dot;
  dot.position = Vec3(0.2, 0.1, 0.08);  // on the plane z = 0.4 x
  dot.radius_pt = 4;
  list.panels[0].points.push_back(dot);
  return list;
}

// The spread of colour (the largest range of one channel) over the pixels
// whose centres `inside` accepts; -1 when it accepts none.
template <class Inside>
int colour_spread(const golden::Pixels& img, Inside inside) {
  int lo[3] = {255, 255, 255}, hi[3] = {0, 0, 0};
  int count = 0;
  for (int y = 0; y < img.height; ++y) {
    for (int x = 0; x < img.width; ++x) {
      if (!inside(Vec2(x + 0.5, y + 0.5))) continue;
      ++count;
      const uint8_t* p = &img.rgba[(size_t(y) * size_t(img.width) + size_t(x)) * 4];
      for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], int(p[k])), hi[k] = std::max(hi[k], int(p[k]));
    }
  }
  return count ? std::max({hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]}) : -1;
}

// The spread of colour over the pixels well inside the panel's first dot (its radius less 1.5 px).
int colour_spread_inside_dot(const golden::Pixels& img, const draw::DrawList& list) {
  const draw::SeenFigure seen = draw::see_figure(list);
  const draw::Point& dot = list.panels[0].points[0];
  const Vec2 c = seen.views[0].view.world_to_pixel(dot.position).head<2>();
  const double r = dot.radius_pt * seen.px_per_pt() - 1.5;
  return colour_spread(img, [&](const Vec2& p) { return (p - c).norm() <= r; });
}

// A point is decided as a whole (draw::point_decision_depth): one colour
// inside, in the PNG and in the rasterised PDF. Decided fragment by fragment,
// the plane cut it into a dark and a dimmed half.
TEST(VectorFigure, ADotOnATiltedGlassPlaneIsOneColourInPngAndPdf) {
  const draw::DrawList list = dot_on_tilted_glass();
  render::Renderer renderer(render::Backend::osmesa);
  const render::Image png = renderer.render(list).image;
  EXPECT_LE(colour_spread_inside_dot(golden::Pixels{png.width, png.height, png.rgba}, list), 3) << "PNG";
  const auto pdf = pdf_raster(list, renderer);
  if (!pdf) GTEST_SKIP() << "pdftocairo (poppler-utils) is not installed";
  EXPECT_LE(colour_spread_inside_dot(*pdf, list), 3) << "PDF";
}

// The dot of dot_on_tilted_glass moved to just beyond the plane's far edge
// (y = 1), on the plane's extension, 3 px beyond it on screen: the edge
// crosses the dot, its centre is in front of no surface, a part of it lies
// over the glass.
draw::DrawList dot_across_a_glass_edge() {
  draw::DrawList list = dot_on_tilted_glass();
  const draw::SeenFigure seen = draw::see_figure(list);
  const draw::ViewTransform& view = seen.views[0].view;
  const Vec3 edge(0.2, 1, 0.08);
  const Vec2 on_edge = view.world_to_pixel(edge).head<2>();
  double beyond = 0;
  while ((view.world_to_pixel(edge + Vec3(0, beyond, 0)).head<2>() - on_edge).norm() < 3) beyond += 1e-4;
  list.panels[0].points[0].position = edge + Vec3(0, beyond, 0);
  return list;
}

// A vector lying in the tilted glass plane (z = 0.4 x), its shaft wide
// enough for the plane's depth to change across it.
draw::DrawList vector_in_tilted_glass() {
  draw::DrawList list = dot_on_tilted_glass();
  draw::Panel& p = list.panels[0];
  p.points.clear();
  draw::Arrow a;
  a.from = Vec3(-0.7, -0.6, -0.28);
  a.to = Vec3(0.6, 0.5, 0.24);
  a.shaft_width_pt = 3;
  a.head_length_pt = 14;
  a.head_width_pt = 10;
  p.arrows.push_back(a);
  return list;
}

// The spread of colour over the pixels well inside the panel's first arrow:
// within its shaft's width less 1.5 px from its centre line (from 10 % to
// 80 % of the shaft), and 1.5 px inside its head's edges.
int colour_spread_inside_arrow(const golden::Pixels& img, const draw::DrawList& list) {
  const draw::SeenFigure seen = draw::see_figure(list);
  const draw::Arrow& arrow = list.panels[0].arrows[0];
  const auto shape = draw::flat_arrow_shape(arrow, seen.views[0].view, seen.px_per_pt());
  if (!shape) return -1;
  const Vec2 a = shape->from.xy, b = shape->shaft_end.xy;
  const double hw = 0.5 * arrow.shaft_width_pt * seen.px_per_pt() - 1.5;
  const Vec2 t = shape->tip.xy, l = shape->base_left, r = shape->base_right;
  const auto inside_by = [](const Vec2& p, const Vec2& u, const Vec2& v, const Vec2& w, double margin) {
    const auto side = [](const Vec2& o, const Vec2& d, const Vec2& q) { return (d - o).x() * (q - o).y() - (d - o).y() * (q - o).x(); };
    const double s = side(u, v, w) > 0 ? 1 : -1;
    for (const auto& [o, d] : {std::pair{u, v}, std::pair{v, w}, std::pair{w, u}}) {
      if (s * side(o, d, p) / (d - o).norm() < margin) return false;
    }
    return true;
  };
  return colour_spread(img, [&](const Vec2& p) {
    const double s = (p - a).dot(b - a) / (b - a).squaredNorm();
    const bool in_shaft = s > 0.1 && s < 0.8 && (p - (a + (b - a) * s)).norm() <= hw;
    return in_shaft || inside_by(p, t, l, r, 1.5);
  });
}

// Ink lying on a surface is decided where it lies, never fragment by
// fragment (draw/look.h): a vector in a glass plane is one colour along its
// shaft and its head, in the PNG and the rasterised PDF; a dot that the
// plane's silhouette crosses, decided in front of every surface at its
// centre, is one colour too (the layer is not composited over the part of
// it inside the silhouette).
TEST(VectorFigure, InkLyingOnGlassIsOneColourInPngAndPdf) {
  render::Renderer renderer(render::Backend::osmesa);
  const draw::DrawList vector = vector_in_tilted_glass();
  const draw::DrawList dot = dot_across_a_glass_edge();
  const render::Image vector_png = renderer.render(vector).image;
  const render::Image dot_png = renderer.render(dot).image;
  EXPECT_LE(colour_spread_inside_arrow(golden::Pixels{vector_png.width, vector_png.height, vector_png.rgba}, vector), 3)
      << "PNG, the vector";
  EXPECT_LE(colour_spread_inside_dot(golden::Pixels{dot_png.width, dot_png.height, dot_png.rgba}, dot), 3) << "PNG, the dot";
  const auto vector_pdf = pdf_raster(vector, renderer);
  if (!vector_pdf) GTEST_SKIP() << "pdftocairo (poppler-utils) is not installed";
  EXPECT_LE(colour_spread_inside_arrow(*vector_pdf, vector), 3) << "PDF, the vector";
  const auto dot_pdf = pdf_raster(dot, renderer);
  ASSERT_TRUE(dot_pdf);
  EXPECT_LE(colour_spread_inside_dot(*dot_pdf, dot), 3) << "PDF, the dot";
}

// A shaded cone arrow in the tilted glass plane of dot_on_tilted_glass,
// `lift` above it along the plane's normal (0: lying in it), its head wide
// enough for the plane to cut it well inside.
draw::DrawList cone_arrow_at_tilted_glass(double lift) {
  draw::DrawList list = dot_on_tilted_glass();
  draw::Panel& p = list.panels[0];
  p.points.clear();
  const Vec3 up = Vec3(-0.4, 0, 1).normalized() * lift;
  draw::Arrow a;
  a.head = draw::ArrowHead::cone;
  a.from = Vec3(-0.7, -0.6, -0.28) + up;
  a.to = Vec3(0.6, 0.5, 0.24) + up;
  a.shaft_width_pt = 4;
  a.head_length_pt = 22;
  a.head_width_pt = 16;
  a.color = draw::Rgba{0.8f, 0.2f, 0.1f, 1.0f};
  p.arrows.push_back(a);
  return list;
}

// Over the pixels of a disc about the cone head's anchor well inside the
// head (draw::ConeHead: the head's section there has two thirds of its base's
// radius, and the base is half the anchor's distance to the tip behind it),
// the largest difference between `img` and what the glass plane of `list`
// would give composited over every one of them (`over`) or over none
// (`none`, the figure without the plane): a head decided as a whole is within
// a few levels of one of the two, a head cut in two tones of neither.
// The largest difference, over the pixels whose centres `inside` accepts,
// between `img` and what the glass plane of `list` would give composited over
// every one of them (`over`) or over none (`none`, the figure without the
// plane): ink decided as a whole is within a few levels of one of the two,
// ink cut in two tones of neither.
template <class Inside>
int off_one_tone(const golden::Pixels& img, const golden::Pixels& none, const draw::DrawList& list, bool over,
                 Inside inside) {
  const draw::Rgba glass = list.panels[0].meshes[0].color;
  int worst = -1;
  for (int y = 0; y < img.height; ++y) {
    for (int x = 0; x < img.width; ++x) {
      if (!inside(Vec2(x + 0.5, y + 0.5))) continue;
      const size_t i = (size_t(y) * size_t(img.width) + size_t(x)) * 4;
      for (int k = 0; k < 3; ++k) {
        const double under = none.rgba[i + size_t(k)];
        const double g = k == 0 ? glass.r : k == 1 ? glass.g : glass.b;
        const double want = over ? 255.0 * glass.a * g + (1 - glass.a) * under : under;
        worst = std::max(worst, int(std::lround(std::abs(img.rgba[i + size_t(k)] - want))));
      }
    }
  }
  return worst;
}

// Over the pixels of a disc about the cone head's anchor well inside the
// head (draw::ConeHead: the head's section there has two thirds of its base's
// radius, and the base is half the anchor's distance to the tip behind it).
int cone_head_off_one_tone(const golden::Pixels& img, const golden::Pixels& none, const draw::DrawList& list, bool over) {
  const draw::SeenFigure seen = draw::see_figure(list);
  const draw::ViewTransform& view = seen.views[0].view;
  const draw::Arrow& arrow = list.panels[0].arrows[0];
  const draw::ConeHead& head = seen.views[0].cone_heads.at(0);
  const Vec3 dir = (arrow.to - arrow.from).normalized();
  const Vec3 base = head.anchor - dir * (0.5 * (arrow.to - head.anchor).norm());
  const Vec2 anchor_px = view.world_to_pixel(head.anchor).head<2>(), base_px = view.world_to_pixel(base).head<2>();
  const double section_px = (2.0 / 3.0) * 0.5 * arrow.head_width_pt * seen.px_per_pt();
  const double r = 0.8 * std::min((base_px - anchor_px).norm(), section_px) - 1;
  return off_one_tone(img, none, list, over, [&](const Vec2& q) { return (q - anchor_px).norm() <= r; });
}

// Over the pixels of the middle of the cone arrow's shaft: from a fifth to
// four fifths of its length, across all of its width but a pixel and a half
// at each edge (anti-aliased, and shaded darkest there).
int cone_shaft_off_one_tone(const golden::Pixels& img, const golden::Pixels& none, const draw::DrawList& list,
                            bool over) {
  const draw::SeenFigure seen = draw::see_figure(list);
  const draw::ViewTransform& view = seen.views[0].view;
  const draw::ConeHead& arrow = seen.views[0].cone_heads.at(0);
  const Vec2 a = view.world_to_pixel(arrow.shaft_from).head<2>(), b = view.world_to_pixel(arrow.shaft_to).head<2>();
  const double half_width = 0.5 * list.panels[0].arrows[0].shaft_width_pt * seen.px_per_pt() - 1.5;
  return off_one_tone(img, none, list, over, [&](const Vec2& q) {
    const double t = (q - a).dot(b - a) / (b - a).squaredNorm();
    return t >= 0.2 && t <= 0.8 && (q - (a + t * (b - a))).norm() <= half_width;
  });
}

// Measures `off` (one of the *_off_one_tone above) on the PNG and on the
// rasterised PDF of `list`, each against the same figure without its plane:
// at most 4 levels in the PNG, 6 in the PDF.
template <class Off>
void expect_one_tone(render::Renderer& renderer, const draw::DrawList& list, bool over, Off off, const std::string& what) {
  draw::DrawList bare = list;
  bare.panels[0].meshes.clear();
  const render::Image png = renderer.render(list).image, bare_png = renderer.render(bare).image;
  EXPECT_LE(off(golden::Pixels{png.width, png.height, png.rgba}, golden::Pixels{bare_png.width, bare_png.height, bare_png.rgba},
                list, over),
            4)
      << "PNG, " << what;
  const auto pdf = pdf_raster(list, renderer);
  if (!pdf) GTEST_SKIP() << "pdftocairo (poppler-utils) is not installed";
  const auto bare_pdf = pdf_raster(bare, renderer);
  ASSERT_TRUE(bare_pdf);
  EXPECT_LE(off(*pdf, *bare_pdf, list, over), 6) << "PDF, " << what;
}

// A shaded cone head is decided as a whole against the glass that cuts it
// (draw/whole_head.h), in the PNG and in the rasterised PDF (whose surface
// layers the same passes give): lying in a glass plane, the plane is over
// none of it; sunk a little behind the plane, over all of it. Decided
// fragment by fragment, the plane cut the head in two tones along its axis.
TEST(VectorFigure, AConeHeadThroughAGlassPlaneIsOneTone) {
  render::Renderer renderer(render::Backend::osmesa);
  for (const double lift : {0.0, -0.02}) {
    expect_one_tone(renderer, cone_arrow_at_tilted_glass(lift), lift < 0, cone_head_off_one_tone,
                    "lift " + std::to_string(lift));
  }
}

// A cone arrow's shaft lying in a glass plane is decided as a whole across
// its width (draw::cone_shaft_across_glass), in the PNG and in the rasterised
// PDF: lying in it, the plane is over none of the shaft; sunk a little behind
// it (by a third of the shaft's radius), over all of it. Decided pixel by
// pixel, the plane tinted the half of the cylinder behind it, a band along
// the shaft.
TEST(VectorFigure, AConeShaftLyingInAGlassPlaneIsOneTone) {
  render::Renderer renderer(render::Backend::osmesa);
  for (const double lift : {0.0, -0.012}) {
    draw::DrawList list = cone_arrow_at_tilted_glass(lift);
    list.panels[0].arrows[0].shaft_width_pt = 12;
    expect_one_tone(renderer, list, lift < 0, cone_shaft_off_one_tone, "lift " + std::to_string(lift));
  }
}

// A glass plane's flat fill beside an opaque cone arrow lying in it, on the
// PDF rasterised at four times its dpi (1200 for a figure at 300, as a reader
// zooms in): no pixel along the shaft's edges, from a fifth to four fifths of
// its length and up to six pixels either side of each edge, lighter than the
// fill, whose green the arrow's red and the fill only darken. Cut on the
// figure's whole pixels, the fill left a staircase of paper along the arrow.
TEST(VectorFigure, AFillBesideAConeArrowLyingInItHasASmoothEdge) {
  render::Renderer renderer(render::Backend::osmesa);
  draw::DrawList list = cone_arrow_at_tilted_glass(0);
  list.panels[0].arrows[0].shaft_width_pt = 6;
  constexpr int kZoom = 4;
  const auto pdf = vector_raster(list, renderer, Format::pdf, kZoom);
  if (!pdf) GTEST_SKIP() << "pdftocairo (poppler-utils) is not installed";
  const draw::SeenFigure seen = draw::see_figure(list);
  const draw::ConeHead& arrow = seen.views[0].cone_heads.at(0);
  const draw::ViewTransform& view = seen.views[0].view;
  const Vec2 a = kZoom * view.world_to_pixel(arrow.shaft_from).head<2>(), b = kZoom * view.world_to_pixel(arrow.shaft_to).head<2>();
  const double edge = kZoom * 0.5 * list.panels[0].arrows[0].shaft_width_pt * seen.px_per_pt();
  const draw::Rgba glass = list.panels[0].meshes[0].color;
  const double fill_green = 255.0 * (glass.a * glass.g + (1 - glass.a));
  int lighter = 0, looked = 0;
  for (int y = 0; y < pdf->height; ++y) {
    for (int x = 0; x < pdf->width; ++x) {
      const Vec2 q(x + 0.5, y + 0.5);
      const double t = (q - a).dot(b - a) / (b - a).squaredNorm();
      if (t < 0.2 || t > 0.8 || std::abs((q - (a + t * (b - a))).norm() - edge) > 6) continue;
      ++looked;
      if (pdf->rgba[(size_t(y) * size_t(pdf->width) + size_t(x)) * 4 + 1] > fill_green + 8) ++lighter;
    }
  }
  EXPECT_GT(looked, 1000);
  EXPECT_EQ(lighter, 0) << "of " << looked << " pixels along the shaft's edges";
}

// A closed curve on the front of a glass sphere, sampled coarsely (14
// chords, each passing up to 0.02 inside the sphere, four times the relative
// bias there), drawn dashed where it is behind glass.
draw::DrawList curve_on_glass_sphere() {
  draw::DrawList list = dot_on_tilted_glass();
  draw::Panel& p = list.panels[0];
  p.points.clear();
  p.meshes = {draw::sphere(Vec3::Zero(), 1, 48)};
  p.meshes[0].color = draw::Rgba{0.43f, 0.66f, 0.86f, 0.3f};
  p.meshes[0].convex = true;
  const Vec3 front = (p.camera.eye - p.camera.target).normalized();
  const Vec3 u = front.cross(Vec3::UnitZ()).normalized(), v = front.cross(u);
  draw::Polyline l;
  for (int i = 0; i < 14; ++i) {
    const double s = 2 * std::numbers::pi * i / 14;
    l.points.push_back((0.6 * front + 0.8 * (std::cos(s) * u + std::sin(s) * v)).normalized());
  }
  l.closed = true;
  l.width_pt = 1.5;
  l.hidden = draw::HiddenStyle::dashed;
  l.hidden_behind_translucent = true;
  p.polylines.push_back(l);
  return list;
}

// Along the middle 80 % of each chord of the panel's first polyline, the
// samples of its centre line (every half pixel) that are not dark ink.
int light_samples_along_curve(const golden::Pixels& img, const draw::DrawList& list) {
  const draw::SeenFigure seen = draw::see_figure(list);
  const draw::Polyline& l = list.panels[0].polylines[0];
  int light = 0;
  for (size_t i = 0; i < l.points.size(); ++i) {
    const Vec2 a = seen.views[0].view.world_to_pixel(l.points[i]).head<2>();
    const Vec2 b = seen.views[0].view.world_to_pixel(l.points[(i + 1) % l.points.size()]).head<2>();
    const int steps = int(std::ceil((b - a).norm() / 0.5));
    for (int k = 0; k <= steps; ++k) {
      const double t = 0.1 + 0.8 * k / steps;
      const Vec2 q = a + (b - a) * t;
      const uint8_t* px = &img.rgba[(size_t(std::floor(q.y())) * size_t(img.width) + size_t(std::floor(q.x()))) * 4];
      if (std::max({px[0], px[1], px[2]}) > 100) ++light;
    }
  }
  return light;
}

// A curve lying on a glass sphere's front is on it, its chords' sagitta
// allowed (draw/chord_sag.h): solid all along in the PNG and the rasterised
// PDF, no ghost dashes between its samples.
TEST(VectorFigure, ACurveOnAGlassSpheresFrontHasNoDashes) {
  render::Renderer renderer(render::Backend::osmesa);
  const draw::DrawList list = curve_on_glass_sphere();
  const render::Image png = renderer.render(list).image;
  EXPECT_EQ(light_samples_along_curve(golden::Pixels{png.width, png.height, png.rgba}, list), 0) << "PNG";
  const auto pdf = pdf_raster(list, renderer);
  if (!pdf) GTEST_SKIP() << "pdftocairo (poppler-utils) is not installed";
  EXPECT_EQ(light_samples_along_curve(*pdf, list), 0) << "PDF";
}

std::string as_text(const std::vector<uint8_t>& bytes) { return std::string(bytes.begin(), bytes.end()); }

TEST(VectorFigure, IdenticalFiguresGiveIdenticalBytes) {
  const draw::DrawList list = draw::primitive_sheet();
  render::Renderer one(render::Backend::osmesa);
  render::Renderer two(render::Backend::osmesa);
  for (const Format f : {Format::pdf, Format::svg}) {
    const auto first = render_vector_figure(list, one, f);
    const auto again = render_vector_figure(list, one, f);
    const auto other = render_vector_figure(list, two, f);
    EXPECT_EQ(first.bytes, again.bytes);
    EXPECT_EQ(first.bytes, other.bytes);
  }
  const std::string pdf = as_text(render_vector_figure(list, one, Format::pdf).bytes);
  EXPECT_NE(pdf.find("/Creator (geofig)"), std::string::npos);
  EXPECT_NE(pdf.find("/CreationDate (20000101000000Z)"), std::string::npos);
}

TEST(VectorFigure, ThePageIsTheFiguresPhysicalSize) {
  const draw::DrawList list = draw::primitive_sheet();  // 1600 x 800 px at 200 dpi: 576 x 288 pt
  render::Renderer renderer(render::Backend::osmesa);
  const std::string pdf = as_text(render_vector_figure(list, renderer, Format::pdf).bytes);
  std::smatch m;
  ASSERT_TRUE(std::regex_search(pdf, m, std::regex(R"(/MediaBox \[ 0 0 ([0-9.]+) ([0-9.]+) \])")));
  EXPECT_DOUBLE_EQ(std::stod(m[1]), 576);
  EXPECT_DOUBLE_EQ(std::stod(m[2]), 288);
  const std::string svg = as_text(render_vector_figure(list, renderer, Format::svg).bytes);
  EXPECT_NE(svg.find("width=\"576pt\" height=\"288pt\""), std::string::npos) << svg.substr(0, 300);
}

TEST(VectorFigure, LabelsAreOutlinesNotPixels) {
  // The label sheet is all labels and no surface: its PDF holds paths, no
  // image and no font; every glyph is filled from the font's outline.
  const draw::DrawList list = figure::label_sheet(typeset::Typesetter());
  render::Renderer renderer(render::Backend::osmesa);
  const auto v = render_vector_figure(list, renderer, Format::pdf);
  const std::string pdf = as_text(v.bytes);
  EXPECT_EQ(pdf.find("/Image"), std::string::npos);
  EXPECT_EQ(pdf.find("/Font"), std::string::npos);
  size_t outlined = 0;
  for (const auto& panel : list.panels) {
    for (const auto& l : panel.labels) outlined += !l.bitmap.outline.empty();
  }
  EXPECT_GT(outlined, 10u);
  EXPECT_LT(v.bytes.size(), 150u * 1024);
}

// A label over a tinted glass plane and an opaque ball, a line running under
// it; with `label` false, the surfaces alone (no label, no line).
draw::DrawList label_over_tinted_plane(bool label) {
  draw::DrawList list = one_panel(260, 200, Vec3(0, -6, 0), draw::Camera().up);
  draw::Panel& p = list.panels[0];
  draw::Mesh plane = draw::parallelogram(Vec3(-1.2, 0, -0.9), Vec3(2.4, 0, 0), Vec3(0, 0, 1.8));
  plane.color = draw::Rgba{0.2f, 0.45f, 0.85f, 0.4f};
  plane.shading = draw::Shading::unlit;
  p.meshes.push_back(plane);
  draw::Mesh ball = draw::sphere(Vec3(0.35, 0.5, 0), 0.35, 32);
  ball.color = draw::Rgba{0.85f, 0.6f, 0.3f, 1};
  p.meshes.push_back(ball);
  if (!label) return list;
  draw::Polyline line;
  line.points = {Vec3(-1, -0.1, 0.02), Vec3(1, -0.1, 0.02)};
  line.width_pt = 1.5f;
  p.polylines.push_back(line);
  draw::Label l;
  l.text = "Wx";
  l.anchor = Vec3(0.1, -0.1, 0);
  l.placement = draw::Anchor::center;
  l.halo_pt = 3;
  l.bitmap = std::get<draw::LabelBitmap>(figure::typeset_label(typeset::Typesetter(), "W_{x}", 20, list.dpi));
  p.labels.push_back(l);
  return list;
}

// Where the halo of label_over_tinted_plane's label lies, off its glyphs (2 px
// clear of any glyph pixel): `on_line` picks the pixels on the line's centre
// row, or those 3 px or more off it.
std::vector<std::pair<int, int>> halo_pixels(const draw::DrawList& list, bool on_line) {
  const draw::SeenFigure seen = draw::see_figure(list);
  const draw::Label& l = list.panels[0].labels[0];
  const double px_per_pt = seen.px_per_pt();
  const Vec2 o = draw::label_origin(l, draw::label_anchor_px(l, seen.views[0].view), px_per_pt);
  const int x0 = int(std::lround(o.x())), y0 = int(std::lround(o.y()));
  const int r = int(std::lround(l.halo_pt * px_per_pt));
  const auto& b = l.bitmap;
  const auto glyph = [&](int x, int y) {
    return x >= 0 && y >= 0 && x < b.width && y < b.height && b.coverage[size_t(y) * size_t(b.width) + size_t(x)] > 0;
  };
  const double line_y = seen.views[0].view.world_to_pixel(list.panels[0].polylines[0].points[0]).y();
  std::vector<std::pair<int, int>> out;
  for (int y = -r; y < b.height + r; ++y) {
    for (int x = -r; x < b.width + r; ++x) {
      bool near_glyph = false, in_halo = false;
      for (int dy = -r; dy <= r; ++dy) {
        for (int dx = -r; dx <= r; ++dx) {
          if (!glyph(x + dx, y + dy)) continue;
          const int d2 = dx * dx + dy * dy;
          near_glyph = near_glyph || d2 <= 4;
          in_halo = in_halo || d2 <= (r - 1) * (r - 1);
        }
      }
      if (near_glyph || !in_halo) continue;
      const double off = std::abs(y0 + y + 0.5 - line_y);
      if (on_line ? off < 0.5 : off >= 3) out.push_back({x0 + x, y0 + y});
    }
  }
  return out;
}

// The largest difference of one channel between two images over `pixels`.
int largest_difference(const golden::Pixels& a, const golden::Pixels& b, const std::vector<std::pair<int, int>>& pixels) {
  int d = 0;
  for (const auto& [x, y] : pixels) {
    const size_t i = (size_t(y) * size_t(a.width) + size_t(x)) * 4;
    for (int k = 0; k < 3; ++k) d = std::max(d, std::abs(int(a.rgba[i + size_t(k)]) - int(b.rgba[i + size_t(k)])));
  }
  return d;
}

// A label's halo knocks out the ink under it and leaves the surfaces as they
// are (draw/look.h): around its glyphs over a tinted plane and a ball, the
// pixels are the surfaces' own (as the figure without label or line has
// them), not a white patch; the line under the halo keeps a sixth of its ink
// at most. In the PNG and the rasterised PDF alike.
TEST(VectorFigure, AHaloOverATintedPlaneKeepsThePlanesColour) {
  render::Renderer renderer(render::Backend::osmesa);
  const draw::DrawList with = label_over_tinted_plane(true);
  const draw::DrawList without = label_over_tinted_plane(false);
  const auto ring = halo_pixels(with, false), on_line = halo_pixels(with, true);
  ASSERT_GT(ring.size(), 200u);
  ASSERT_GT(on_line.size(), 6u);
  const auto pixels = [](const render::Image& i) { return golden::Pixels{i.width, i.height, i.rgba}; };
  const golden::Pixels png = pixels(renderer.render(with).image), bare = pixels(renderer.render(without).image);
  // The line drawn without its label: how much ink the halo had to take away.
  draw::DrawList line_alone = with;
  line_alone.panels[0].labels.clear();
  const golden::Pixels line_png = pixels(renderer.render(line_alone).image);
  const int ink = largest_difference(line_png, bare, on_line);
  ASSERT_GT(ink, 100) << "the line is dark ink over the plane";
  const int left = int(std::ceil((1 - double(draw::look::kHaloOpacity)) * ink));  // what the halo leaves of it
  EXPECT_LE(largest_difference(png, bare, ring), 1) << "PNG: the surfaces around the glyphs";
  EXPECT_LE(largest_difference(png, bare, on_line), left + 2)
      << "PNG: the line under the halo";
  for (const Format f : {Format::pdf, Format::svg}) {
    const char* name = f == Format::pdf ? "PDF" : "SVG";
    const auto page = vector_raster(with, renderer, f);
    if (!page) {
      std::printf("%s not checked: its rasterizer (pdftocairo, rsvg-convert) is not installed\n", name);
      continue;
    }
    const auto bare_page = vector_raster(without, renderer, f);
    ASSERT_TRUE(bare_page);
    EXPECT_LE(largest_difference(*page, *bare_page, ring), 4) << name << ": the surfaces around the glyphs";
    EXPECT_LE(largest_difference(*page, *bare_page, on_line), left + 6) << name << ": the line under the halo";
  }
  const auto images = [&](const draw::DrawList& l) {
    const std::string bytes = as_text(render_vector_figure(l, renderer, Format::pdf).bytes);
    size_t n = 0;
    for (size_t at = bytes.find("/Subtype /Image"); at != std::string::npos; at = bytes.find("/Subtype /Image", at + 1)) ++n;
    return n;
  };
  EXPECT_EQ(images(with), images(without)) << "the ball's image once, though the halo paints it again";
}

// Faint ink over white paper: an arrow at opacity 0.3 (its shaft runs on
// under its head) and a mesh outline's two crossing segments (two strokes of
// one item), both of one object each; `two_items`: the segments are two items.
draw::DrawList faint_ink(bool two_items) {
  draw::DrawList list = one_panel(300, 240, Vec3(3, -4, 2.5), Vec3(0, 0, 1));
  draw::Panel& p = list.panels[0];
  const draw::Rgba faint{0, 0, 0, 0.3f};
  draw::Arrow a;
  a.from = Vec3(-0.9, -0.2, 0);
  a.to = Vec3(0.1, 0.6, 0);
  a.shaft_width_pt = 3;
  a.head_length_pt = 12;
  a.head_width_pt = 9;
  a.color = faint;
  a.object_id = 1;
  p.arrows.push_back(a);
  for (const auto& [from, to] : {std::pair{Vec3(0.2, -0.9, 0), Vec3(0.9, 0.2, 0)}, std::pair{Vec3(0.2, 0.1, 0), Vec3(0.9, -0.8, 0)}}) {
    draw::Polyline l;
    l.points = {from, to};
    l.width_pt = 3;
    l.color = faint;
    l.object_id = two_items ? int(p.polylines.size()) + 2 : 2;
    p.polylines.push_back(l);
  }
  return list;
}

// The darkest red level of the image: faint black ink at opacity 0.3 once
// over white is 255 * 0.7, about 178; twice, about 125.
int darkest(const golden::Pixels& img) {
  int lo = 255;
  for (size_t k = 0; k < img.rgba.size(); k += 4) lo = std::min(lo, int(img.rgba[k]));
  return lo;
}

TEST(VectorFigure, AFaintItemIsNoDarkerWhereItsPartsOverlapInPdfAndSvg) {
  render::Renderer renderer(render::Backend::osmesa);
  const auto pdf = pdf_raster(faint_ink(false), renderer);
  if (!pdf) GTEST_SKIP() << "pdftocairo (poppler-utils) is not installed";
  EXPECT_GE(darkest(*pdf), 175) << "PDF: the arrow's shaft under its head, or the crossing, is darker";
  EXPECT_LE(darkest(*pdf), 181) << "PDF: the faint ink is drawn at its opacity";
  if (const auto svg = vector_raster(faint_ink(false), renderer, Format::svg)) {
    EXPECT_GE(darkest(*svg), 175) << "SVG (rsvg-convert): darker where its parts overlap";
    EXPECT_LE(darkest(*svg), 181) << "SVG (rsvg-convert): the faint ink is drawn at its opacity";
  }
  // Two faint items that cross are two objects: darker where they cross.
  EXPECT_LE(darkest(*pdf_raster(faint_ink(true), renderer)), 135);
}

// Seen from above: a faint item of two segments, one far (z = 0) and one near
// (z = 0.2), and between them in depth an opaque red line of another item
// that crosses the near segment only.
draw::DrawList faint_item_around_another() {
  draw::DrawList list = one_panel(300, 240, Vec3(0, 0, 5), Vec3(0, 1, 0));
  draw::Panel& p = list.panels[0];
  const auto line = [&](const Vec3& a, const Vec3& b, const draw::Rgba& c, int id) {
    draw::Polyline l;
    l.points = {a, b};
    l.width_pt = 3;
    l.color = c;
    l.object_id = id;
    p.polylines.push_back(l);
  };
  line(Vec3(-0.8, -0.5, 0), Vec3(-0.2, -0.5, 0), {0, 0, 0, 0.3f}, 1);
  line(Vec3(0.5, -0.5, 0.1), Vec3(0.5, 0.5, 0.1), {1, 0, 0, 1}, 2);
  line(Vec3(0.2, 0, 0.2), Vec3(0.8, 0, 0.2), {0, 0, 0, 0.3f}, 1);
  return list;
}

TEST(VectorFigure, AFaintItemsGroupKeepsThePaintersOrderOfOtherInk) {
  const draw::DrawList list = faint_item_around_another();
  render::Renderer renderer(render::Backend::osmesa);
  const auto pdf = pdf_raster(list, renderer);
  if (!pdf) GTEST_SKIP() << "pdftocairo (poppler-utils) is not installed";
  const draw::SeenFigure seen = draw::see_figure(list);  // held: the view is a reference into it
  const draw::ViewTransform& view = seen.views[0].view;
  const Vec2 at = 0.5 * (view.world_to_pixel(Vec3(0.5, 0, 0.1)).head<2>() + view.world_to_pixel(Vec3(0.5, 0, 0.2)).head<2>());
  const uint8_t* c = &pdf->rgba[(size_t(at.y()) * size_t(pdf->width) + size_t(at.x())) * 4];
  // The near faint segment over the red line: 255 * 0.7 red; under it, pure red.
  EXPECT_NEAR(int(c[0]), 178, 6) << "the near segment went under the red line with its item's far one";
  EXPECT_LE(int(c[1]), 6);
}

}  // namespace
}  // namespace geofig::vector
