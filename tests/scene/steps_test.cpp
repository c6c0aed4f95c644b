// Builds (figure: {steps: N}): which items each step draws, the expression
// variable `step`, the refusals at their line and column, and the pixels — an
// item left out of a step leaves no ink there, a surface that appears at a
// step hides what is behind it from that step on, and every step is framed
// by one camera fitted over all of them.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "figure/figure_drawlist.h"
#include "render/renderer.h"
#include "scene/loader.h"

namespace geofig::scene {
namespace {

std::vector<Figure> steps_of(const std::string& text) {
  const SceneDocument doc = parse_scene_text(text, "build.yaml");
  std::vector<Figure> out;
  for (int k = 1; k <= std::max(doc.steps, 1); ++k) out.push_back(evaluate_scene(doc, {}, 0, k));  // a scene without steps once
  return out;
}

std::string error_of(const std::string& text) {
  try {
    (void)steps_of(text);
  } catch (const SceneError& e) {
    return e.formatted();
  }
  return "(no error)";
}

// The x coordinates of the points step k draws, in order: which items it drew.
std::string xs_drawn(const std::vector<Figure>& steps, int k) {
  std::string xs;
  for (const PointMark& p : steps[size_t(k - 1)].panels[0].points) xs += std::to_string(int(p.at.x()));
  return xs;
}

TEST(Steps, ShowAndHideChooseTheStepsAnItemIsDrawnIn) {
  const auto steps = steps_of(
      "figure: {steps: 4}\n"
      "draw:\n"
      "  - {point: [0, 0, 0]}\n"
      "  - {point: [1, 0, 0], show: 2-}\n"
      "  - {point: [2, 0, 0], show: 1-3}\n"
      "  - {point: [3, 0, 0], show: [1, 3]}\n"
      "  - {point: [4, 0, 0], hide: 4-}\n"
      "  - {point: [5, 0, 0], show: -2}\n"
      "  - {point: [6, 0, 0], show: 2-, hide: 3}\n");
  ASSERT_EQ(steps.size(), 4u);
  const auto drawn = [&](int k) { return xs_drawn(steps, k); };
  EXPECT_EQ(drawn(1), "02345");
  EXPECT_EQ(drawn(2), "012456");
  EXPECT_EQ(drawn(3), "01234");
  EXPECT_EQ(drawn(4), "016");
  EXPECT_EQ(steps[2].step, 3);
  EXPECT_EQ(steps[2].steps, 4);
}

TEST(Steps, StepIsAVariableOfEveryExpression) {
  const auto steps = steps_of(
      "figure: {steps: 3}\n"
      "let:\n"
      "  p: {point: '[step, 0, 0]'}\n"
      "draw:\n"
      "  - {point: p, label: 'p_{= step}'}\n"
      "  - {segment: [[0, 0, 0], [1, 0, 0]], opacity: 'if(step < 3, 1, 0.25)'}\n");
  for (int k = 1; k <= 3; ++k) {
    const PanelSpec& p = steps[size_t(k - 1)].panels[0];
    EXPECT_EQ(p.points[0].at.x(), k);
    EXPECT_EQ(p.points[0].label->text, "p_" + std::to_string(k));
    EXPECT_FLOAT_EQ(p.lines[0].color.a, k < 3 ? 1.0f : 0.25f);
  }
  // Evaluated without a step (inspect, serve): the last, everything revealed.
  const Figure last = evaluate_scene(parse_scene_text("figure: {steps: 3}\ndraw:\n  - {point: [0, 0, 0], show: 3}\n", "b.yaml"));
  EXPECT_EQ(last.step, 3);
  EXPECT_EQ(last.panels[0].points.size(), 1u);
}

// `when:` is an item's condition on any value the scene knows, the step among
// them: beside show:, a build can draw an item in the steps a formula picks.
TEST(Steps, WhenTakesTheStepAsEveryExpressionDoes) {
  const auto steps = steps_of(
      "figure: {steps: 4}\n"
      "draw:\n"
      "  - {point: [0, 0, 0], when: 'step % 2 == 0'}\n"
      "  - {point: [1, 0, 0], when: 'step >= 3', show: -3}\n");
  const auto drawn = [&](int k) { return xs_drawn(steps, k); };
  EXPECT_EQ(drawn(1), "");
  EXPECT_EQ(drawn(2), "0");
  EXPECT_EQ(drawn(3), "1");
  EXPECT_EQ(drawn(4), "0");
}

TEST(Steps, RefusalsSayWhereAndWhy) {
  const std::pair<const char*, const char*> cases[] = {
      {"figure: {steps: 3}\ndraw:\n  - {point: [0, 0, 0], show: 2-4}\n",
       "build.yaml:3:30: error: show: 2-4 is outside the figure's steps, 1 to 3"},
      {"figure: {steps: 3}\ndraw:\n  - {point: [0, 0, 0], show: [1, 0]}\n",
       "build.yaml:3:34: error: show: 0 is outside the figure's steps, 1 to 3"},
      {"figure: {steps: 3}\ndraw:\n  - {point: [0, 0, 0], hide: 3-1}\n",
       "build.yaml:3:30: error: hide: the range 3-1 ends before it starts"},
      {"figure: {steps: 3}\ndraw:\n  - {point: [0, 0, 0], show: two}\n",
       "build.yaml:3:30: error: show is a step (3), a range of steps (2-, -3, 1-3) or a list of them ([1, 3])"},
      {"draw:\n  - {point: [0, 0, 0], show: 2-}\n",
       "build.yaml:2:30: error: show names steps of a build, and the figure has none: give it figure: {steps: N}"},
      {"figure: {steps: 0}\ndraw:\n  - {point: [0, 0, 0]}\n", "build.yaml:1:17: error: steps (the pages of a build) is a whole number from 1 to 100"},
      {"figure: {steps: 2}\nanimate: {frames: 3}\ndraw:\n  - {point: [0, 0, 0]}\n",
       "build.yaml:1:17: error: a figure with steps is a build of pages, not an animation: give it either steps or animate"},
      {"figure: {steps: 2}\nparams: {step: 1}\ndraw:\n  - {point: [0, 0, 0]}\n",
       "build.yaml:2:16: error: step is the number of the build's step (figure: {steps: N}); name the parameter otherwise"},
  };
  for (const auto& [text, expected] : cases) EXPECT_EQ(error_of(text), expected) << text;
}

// A top view, 100 px per unit, the origin at pixel (200, 200): a segment along
// y = 0 under an opaque square over x in [0.5, 1.5] that appears at step 2,
// and a point at (-1, 1) drawn in step 1 only.
constexpr const char* kTopView =
    "figure: {size: [400, 400], dpi: 100, steps: 2}\n"
    "camera: {projection: orthographic, target: [0, 0, 0], height: 4}\n"
    "draw:\n"
    "  - {segment: [[-1.5, 0, 0], [1.8, 0, 0]], width: 2}\n"
    "  - {plane: {span: [[1, 0, 0], [0, 1, 0]]}, at: [0.5, -0.5, 1], opacity: 1, color: sand, show: 2-}\n"
    "  - {point: [-1, 1, 0], radius: 6, show: 1}\n";

struct Pixels {
  render::Image image;
  bool paper(int x, int y) const {
    const uint8_t* p = image.pixel(x, y);
    return p[0] == 255 && p[1] == 255 && p[2] == 255;
  }
  bool dark(int x, int y) const { return image.pixel(x, y)[0] < 100; }
};

std::vector<Pixels> render_steps(const std::string& text) {
  const typeset::Typesetter t;
  const auto seen = figure::see_scene_steps(steps_of(text), t);
  render::Renderer r(render::Backend::osmesa);
  std::vector<Pixels> out;
  for (const auto& s : seen) out.push_back({r.render(s).image});
  return out;
}

TEST(Steps, AnItemLeftOutOfAStepLeavesNoInk) {
  const auto steps = render_steps(kTopView);
  // The point at (-1, 1): pixel (100, 100), its disc 6 pt = 8 px round it.
  EXPECT_TRUE(steps[0].dark(100, 100));
  for (int y = 85; y <= 115; ++y) {
    for (int x = 85; x <= 115; ++x) ASSERT_TRUE(steps[1].paper(x, y)) << "ink at " << x << "," << y << " in step 2";
  }
}

TEST(Steps, ASurfaceThatAppearsHidesWhatIsBehindItFromItsStepOn) {
  const auto steps = render_steps(kTopView);
  // Along the segment under the square (x from 0.6 to 1.4: pixels 260..340):
  // solid in step 1; in step 2 dashed, the square's colour between the dashes.
  int solid1 = 0, dark2 = 0, gaps2 = 0;
  for (int x = 260; x <= 340; ++x) {
    solid1 += steps[0].dark(x, 200);
    dark2 += steps[1].dark(x, 200);
    gaps2 += !steps[1].dark(x, 200) && !steps[1].paper(x, 200);
  }
  EXPECT_EQ(solid1, 81);
  EXPECT_GT(dark2, 10) << "the hidden part is drawn dashed";
  EXPECT_GT(gaps2, 10) << "with the surface between the dashes";
  // Where nothing covers it the segment stays solid in both steps.
  for (int x = 100; x <= 190; ++x) EXPECT_TRUE(steps[1].dark(x, 200)) << x;
}

TEST(Steps, EveryStepIsFramedByOneCameraFittedOverAll) {
  // The second point appears at step 2 far out: fitted alone, step 1 would be
  // framed closer; fitted over both, both steps have the same camera.
  const typeset::Typesetter t;
  const auto seen = figure::see_scene_steps(steps_of("figure: {size: [400, 300], steps: 2}\n"
                                                     "camera: {elevation: 20, azimuth: -60, fit: content}\n"
                                                     "draw:\n"
                                                     "  - {segment: [[0, 0, 0], [1, 0, 0]]}\n"
                                                     "  - {point: [0, 4, 0], show: 2}\n"),
                                            t);
  ASSERT_EQ(seen.size(), 2u);
  const auto& c1 = seen[0].list.panels[0].camera;
  const auto& c2 = seen[1].list.panels[0].camera;
  EXPECT_TRUE(c1.eye.isApprox(c2.eye, 1e-12));
  EXPECT_TRUE(c1.target.isApprox(c2.target, 1e-12));
  const auto alone = figure::see_scene_figure(steps_of("figure: {size: [400, 300], steps: 2}\n"
                                                       "camera: {elevation: 20, azimuth: -60, fit: content}\n"
                                                       "draw:\n"
                                                       "  - {segment: [[0, 0, 0], [1, 0, 0]]}\n")[0],
                                              t);
  EXPECT_LT((alone.list.panels[0].camera.eye - alone.list.panels[0].camera.target).norm(),
            (c1.eye - c1.target).norm());
}

}  // namespace
}  // namespace geofig::scene
