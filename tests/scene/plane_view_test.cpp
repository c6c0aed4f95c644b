// The default view of a panel without a camera: a panel whose items all lie
// in z = 0 is seen as the plane (orthographic, down −z, x right, y up, fitted
// to its content), seen in the pixels; one item of space keeps the view of
// space; a written camera is kept; an animation keeps space; a build takes the
// plane's view in every step or in none.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "figure/figure_drawlist.h"
#include "render/renderer.h"
#include "scene/loader.h"
#include "scene/plane_view.h"

namespace geofig::scene {
namespace {

Figure figure_of(const std::string& text, int step = 0) {
  return evaluate_scene(parse_scene_text(text, "plane.yaml"), {}, 0, step);
}

CameraChoice choice_of(const std::string& text) { return figure_of(text).panels.at(0).camera.choice; }

// The box of the pixels of one colour and, along its long side, where the
// colour is widest across it: an arrow's head, at its tip.
struct Ink {
  int x0 = 1 << 30, x1 = -1, y0 = 1 << 30, y1 = -1;
  int widest_at = -1;  // a column (horizontal ink) or a row (vertical ink)
};

template <class IsColour>
Ink ink_of(const render::Image& image, IsColour is_colour) {
  Ink ink;
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      if (!is_colour(image.pixel(x, y))) continue;
      ink.x0 = std::min(ink.x0, x), ink.x1 = std::max(ink.x1, x);
      ink.y0 = std::min(ink.y0, y), ink.y1 = std::max(ink.y1, y);
    }
  }
  const bool horizontal = ink.x1 - ink.x0 > ink.y1 - ink.y0;
  int widest = 0;
  for (int a = horizontal ? ink.x0 : ink.y0; a <= (horizontal ? ink.x1 : ink.y1); ++a) {
    int across = 0;
    for (int b = horizontal ? ink.y0 : ink.x0; b <= (horizontal ? ink.y1 : ink.x1); ++b) {
      across += is_colour(horizontal ? image.pixel(a, b) : image.pixel(b, a));
    }
    if (across > widest) widest = across, ink.widest_at = a;
  }
  return ink;
}

bool reddish(const uint8_t* p) { return p[0] > p[1] + 80 && p[0] > p[2] + 80; }   // red #d6402b
bool bluish(const uint8_t* p) { return p[2] > p[0] + 80 && p[2] > p[1] + 40; }    // blue #1f5fbf

TEST(PlaneView, APlaneOnlySceneIsSeenWithXRightAndYUp) {
  const std::string text =
      "figure: {size: [400, 400], dpi: 100}\n"
      "draw:\n"
      "  - {vector: [1, 0], color: red}\n"
      "  - {vector: [0, 1], color: blue}\n";
  const Figure f = figure_of(text);
  ASSERT_EQ(f.panels.size(), 1u);
  EXPECT_EQ(f.panels[0].camera.choice, CameraChoice::plane_default);
  const typeset::Typesetter t;
  const draw::SeenFigure seen = figure::see_scene_figure(f, t);
  EXPECT_EQ(seen.list.panels[0].camera.projection, draw::Projection::orthographic);
  render::Renderer r(render::Backend::osmesa);
  const render::Image image = r.render(seen).image;
  const Ink red = ink_of(image, reddish), blue = ink_of(image, bluish);
  ASSERT_GE(red.x1, 0) << "no red ink";
  ASSERT_GE(blue.x1, 0) << "no blue ink";
  // [1, 0]: long across, thin down (no slant), its head at the right end.
  EXPECT_GT(red.x1 - red.x0, 100);
  EXPECT_LT(red.y1 - red.y0, 14) << "[1, 0] is level: one row from start to end, a head's width";
  EXPECT_GT(red.widest_at, (red.x0 + 2 * red.x1) / 3) << "the head of [1, 0] is at its right";
  // [0, 1]: long down the image, thin across, its head at the top.
  EXPECT_GT(blue.y1 - blue.y0, 100);
  EXPECT_LT(blue.x1 - blue.x0, 14) << "[0, 1] is upright: one column";
  EXPECT_LT(blue.widest_at, (2 * blue.y0 + blue.y1) / 3) << "the head of [0, 1] is at its top";
  // Both start at the origin: [1, 0] leaves the foot of [0, 1] to the right.
  EXPECT_NEAR((red.y0 + red.y1) / 2.0, blue.y1, 6);
  EXPECT_NEAR(red.x0, (blue.x0 + blue.x1) / 2.0, 6);
  // Fitted: the drawing fills the panel within its margins (2 mm at 100 dpi is 8 px).
  EXPECT_LT(std::min(red.x0, blue.x0), 40);
  EXPECT_GT(red.x1, 360);
}

TEST(PlaneView, OneItemOfSpaceKeepsTheViewOfSpace) {
  EXPECT_EQ(choice_of("draw:\n  - {vector: [1, 0]}\n  - {point: [0, 0, 1]}\n"), CameraChoice::space_default);
  EXPECT_EQ(choice_of("draw:\n  - {vector: [1, 0]}\n  - {sphere: {center: [0, 0, 0], radius: 0.5}}\n"),
            CameraChoice::space_default);
  const Figure f = figure_of("draw:\n  - {vector: [1, 0]}\n  - {vector: [0, 0, 1]}\n");
  const CameraSpec& c = f.panels[0].camera;
  EXPECT_EQ(c.projection, ProjectionKind::perspective);
  EXPECT_FALSE(c.fit_margin_px.has_value()) << "the view of space as it always was";
  EXPECT_TRUE(c.eye.isApprox(CameraSpec{}.eye));
}

TEST(PlaneView, WhatIsDrawnDecidesNotHowItIsWritten) {
  // Values of space in z = 0, and a rotation about ez of one (rounding in z), are of the plane.
  EXPECT_EQ(choice_of("draw:\n  - {vector: [1, 0.5, 0]}\n  - {vector: 'rotation(ez, 30 deg) * [1, 0, 0]'}\n"),
            CameraChoice::plane_default);
  EXPECT_EQ(choice_of("draw:\n  - {plane: {span: [[1, 0], [0, 1]]}}\n  - {disc: {center: [0, 0], normal: ez, radius: 1}}\n"),
            CameraChoice::plane_default);
  // A backdrop a hair below the ink is of the plane (1 % of the drawing's width: 0.01 of 1)...
  EXPECT_EQ(choice_of("draw:\n  - {vector: [1, 0]}\n  - {disc: {center: [0, 0, -0.01], normal: ez, radius: 0.5}}\n"),
            CameraChoice::plane_default);
  // ... and not farther; a disc standing up has depth.
  EXPECT_EQ(choice_of("draw:\n  - {vector: [1, 0, 0.02]}\n"), CameraChoice::space_default);
  EXPECT_EQ(choice_of("draw:\n  - {disc: {center: [0, 0], normal: ex, radius: 1}}\n"), CameraChoice::space_default);
  // A drawing flat at another height is seen from above the same.
  EXPECT_EQ(choice_of("draw:\n  - {segment: [[0, 0, 2], [1, 1, 2]]}\n  - {point: [1, 0, 2]}\n"),
            CameraChoice::plane_default);
}

TEST(PlaneView, AWrittenCameraIsKept) {
  const Figure f = figure_of("camera: {elevation: 20, azimuth: -60}\ndraw:\n  - {vector: [1, 0]}\n");
  EXPECT_EQ(f.panels[0].camera.choice, CameraChoice::written);
  EXPECT_EQ(f.panels[0].camera.projection, ProjectionKind::perspective);
  // A panel's own camera is kept; its neighbour without one takes the plane's.
  const Figure two = figure_of(
      "panels:\n"
      "  - camera: {elevation: 30, azimuth: -40, fit: content}\n"
      "    draw: [{vector: [1, 0]}]\n"
      "  - draw: [{vector: [0, 1]}]\n");
  EXPECT_EQ(two.panels[0].camera.choice, CameraChoice::written);
  EXPECT_EQ(two.panels[0].camera.projection, ProjectionKind::perspective);
  EXPECT_EQ(two.panels[1].camera.choice, CameraChoice::plane_default);
  EXPECT_EQ(two.panels[1].camera.projection, ProjectionKind::orthographic);
  EXPECT_TRUE(two.panels[1].camera.up.isApprox(Vec3::UnitY()));
}

TEST(PlaneView, AnAnimationKeepsTheViewOfSpace) {
  EXPECT_EQ(choice_of("params: {t: 0}\nanimate: {frames: 3, params: {t: {from: 0, to: 1}}}\n"
                      "draw:\n  - {vector: '[1, t]'}\n"),
            CameraChoice::space_default);
}

TEST(PlaneView, ABuildTakesThePlanesViewInEveryStepOrInNone) {
  const auto steps_of = [](const std::string& text) {
    std::vector<Figure> steps;
    for (int k = 1; k <= 2; ++k) steps.push_back(figure_of(text, k));
    agree_default_views(steps);
    return steps;
  };
  const auto plane = steps_of("figure: {steps: 2}\ndraw:\n  - {vector: [1, 0]}\n  - {vector: [0, 1], show: 2}\n");
  for (const Figure& s : plane) EXPECT_EQ(s.panels[0].camera.choice, CameraChoice::plane_default);
  // Step 2 shows a vector of space: step 1, of the plane alone, is framed as space too.
  const auto space = steps_of("figure: {steps: 2}\ndraw:\n  - {vector: [1, 0]}\n  - {vector: [0, 0, 1], show: 2}\n");
  EXPECT_EQ(figure_of("figure: {steps: 2}\ndraw:\n  - {vector: [1, 0]}\n  - {vector: [0, 0, 1], show: 2}\n", 1)
                .panels[0].camera.choice,
            CameraChoice::plane_default)
      << "alone, step 1 is of the plane";
  for (const Figure& s : space) EXPECT_EQ(s.panels[0].camera.choice, CameraChoice::space_default);
  // A step that draws nothing (nothing to frame: space, alone) has no say.
  const std::string late = "figure: {steps: 2}\ndraw:\n  - {vector: [1, 0], show: 2}\n";
  EXPECT_EQ(figure_of(late, 1).panels[0].camera.choice, CameraChoice::space_default);
  for (const Figure& s : steps_of(late)) EXPECT_EQ(s.panels[0].camera.choice, CameraChoice::plane_default);
}

}  // namespace
}  // namespace geofig::scene
