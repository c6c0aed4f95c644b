// The visibility of strokes decided from a depth buffer, without GL: a
// synthetic panel depth with an opaque block and a translucent one.
#include <gtest/gtest.h>

#include "vector/stroke_visibility.h"

namespace geofig::vector {
namespace {

// 100 x 20 pixels at (10, 30) of the image, orthographic depth 1..11; an
// opaque block over columns [40, 60) at window depth 0.2, one translucent
// layer with a surface over [70, 80) at 0.3 (none elsewhere: the peel's 0).
render::PanelDepth synthetic() {
  render::PanelDepth d;
  d.viewport = {10, 30, 100, 20};
  d.near = 1;
  d.far = 11;
  d.orthographic = true;
  d.has_opaque = true;
  d.opaque.assign(100 * 20, 1.0f);
  d.layer_depths.assign(1, std::vector<float>(100 * 20, 0.0f));
  d.layers.resize(1);
  for (int y = 0; y < 20; ++y) {
    for (int x = 40; x < 60; ++x) d.opaque[size_t(y * 100 + x)] = 0.2f;
    for (int x = 70; x < 80; ++x) d.layer_depths[0][size_t(y * 100 + x)] = 0.3f;
  }
  return d;
}

TEST(StrokeVisibility, SwitchesAtTheBlocksEdgesWithinABisectedHair) {
  const render::PanelDepth d = synthetic();
  const DepthOracle oracle(d);
  // Across the panel at window depth 0.5 (NDC 0): behind both blocks.
  const draw::ScreenPoint a{{10, 40.5}, 0.0}, b{{110, 40.5}, 0.0};
  const auto runs = runs_along(oracle, a, b);
  ASSERT_EQ(runs.size(), 5u);
  const auto x_at = [&](double t) { return a.xy.x() + t * (b.xy.x() - a.xy.x()); };
  // Hidden ink goes before every layer, ink behind the translucent block
  // before its layer, the rest after it.
  EXPECT_EQ(runs[0].sight, (Sight{Seen::front, 1}));
  EXPECT_EQ(runs[1].sight, (Sight{Seen::hidden, -1}));
  EXPECT_EQ(runs[2].sight, (Sight{Seen::front, 1}));
  EXPECT_EQ(runs[3].sight, (Sight{Seen::behind_translucent, 0}));
  EXPECT_EQ(runs[4].sight, (Sight{Seen::front, 1}));
  // The occluder is the farthest depth within one pixel (as the PNG's ink
  // shader takes it), so the hidden run starts a pixel inside the block's
  // columns 50..70 of the image and ends a pixel before its end; so is the
  // translucent layer and the nearest translucent surface (ink lying on a
  // surface seen at a slant is in front of it all along, draw/look.h), so
  // the run behind the translucent block is a pixel inside it too.
  EXPECT_NEAR(x_at(runs[1].t0), 10 + 41, 1.0 / 128);
  EXPECT_NEAR(x_at(runs[1].t1), 10 + 59, 1.0 / 128);
  EXPECT_NEAR(x_at(runs[3].t0), 10 + 71, 1.0 / 128);
  EXPECT_NEAR(x_at(runs[3].t1), 10 + 79, 1.0 / 128);
  EXPECT_DOUBLE_EQ(runs.front().t0, 0);
  EXPECT_DOUBLE_EQ(runs.back().t1, 1);
  for (size_t i = 1; i < runs.size(); ++i) EXPECT_DOUBLE_EQ(runs[i].t0, runs[i - 1].t1);
}

TEST(StrokeVisibility, InkOnASurfaceIsNotHiddenByIt) {
  const render::PanelDepth d = synthetic();
  const DepthOracle oracle(d);
  // At the block's own depth (window 0.2 is NDC -0.6): the bias towards the eye keeps it seen.
  EXPECT_EQ(oracle.classify({10 + 50.5, 40.5}, -0.6).seen, Seen::front);
  EXPECT_EQ(oracle.classify({10 + 50.5, 40.5}, -0.5).seen, Seen::hidden);
  // In front of the translucent block: after its layer; behind it: before, and seen through it.
  EXPECT_EQ(oracle.classify({10 + 75.5, 40.5}, -0.5), (Sight{Seen::front, 1}));
  EXPECT_EQ(oracle.classify({10 + 75.5, 40.5}, 0.0), (Sight{Seen::behind_translucent, 0}));
}

TEST(StrokeVisibility, APanelWithoutSurfacesHidesNothing) {
  render::PanelDepth d = synthetic();
  d.has_opaque = false;
  d.layers.clear();
  d.layer_depths.clear();
  const DepthOracle oracle(d);
  const auto runs = runs_along(oracle, {{10, 40.5}, 0.9}, {{110, 40.5}, 0.9});
  ASSERT_EQ(runs.size(), 1u);
  EXPECT_EQ(runs[0].sight, (Sight{Seen::front, 0}));
}

}  // namespace
}  // namespace geofig::vector
