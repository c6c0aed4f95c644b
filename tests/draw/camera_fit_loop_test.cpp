// Framing and placement solved together, without GL: a label that placement
// moves off the ink is framed where it went (one fit and one placement leave
// it beyond the margin); a label wider than its panel is left out of the fit,
// so the drawing stays whole, and the figure names it and what would fit;
// panels that share a scale show one unit at one length.
#include <gtest/gtest.h>

#include <algorithm>

#include "draw/camera_fit.h"
#include "draw/camera_fit_loop.h"
#include "draw/label_placement.h"
#include "draw/screen_ink.h"
#include "draw/test_bitmap.h"

namespace geofig::draw {
namespace {

constexpr double kMargin = 6;

Camera looking_down() {
  Camera cam;
  cam.projection = Projection::orthographic;
  cam.eye = Vec3(0, 0, 10);
  cam.target = Vec3::Zero();
  cam.up = Vec3(0, 1, 0);
  cam.ortho_height = 30;  // far too large: the fit chooses
  return cam;
}

// A square hatched with horizontal lines closer than a label is high, and a
// label at its lower right corner that prefers the left: on the hatching
// wherever it is inside the square, so placement sends it out of the square.
DrawList hatched_square(const std::string& text) {
  DrawList list;
  list.width_px = 400;
  list.height_px = 300;
  list.dpi = 72;  // a point is a pixel
  list.panels.push_back(full_image_panel(list, looking_down()));
  Panel& p = list.panels[0];
  for (int k = 0; k <= 20; ++k) {
    Polyline l;
    l.points = {Vec3(-1, -1 + 0.1 * k, 0), Vec3(1, -1 + 0.1 * k, 0)};
    l.width_pt = 1;
    l.object_id = 1;
    p.polylines.push_back(l);
  }
  Label l;
  l.text = text;
  l.anchor = Vec3(1, -1, 0);
  l.placement = Anchor::left;
  l.offset_pt = 3;
  l.bitmap = test_label_bitmap(text, 12);
  l.movable = true;
  l.object_id = 2;
  p.labels.push_back(l);
  return list;
}

bool inside_margins(const SeenFigure& f, size_t panel, const Label& l) {
  const Panel& p = f.list.panels[panel];
  const Vec2 o = label_origin(l, label_anchor_px(l, f.views[panel].view), f.px_per_pt());
  return o.x() >= p.viewport.x + kMargin - 1 && o.y() >= p.viewport.y + kMargin - 1 &&
         o.x() + l.bitmap.width <= p.viewport.x + p.viewport.width - kMargin + 1 &&
         o.y() + l.bitmap.height <= p.viewport.y + p.viewport.height - kMargin + 1;
}

bool strokes_inside(const SeenFigure& f, size_t panel) {
  const Panel& p = f.list.panels[panel];
  for (const Polyline& l : p.polylines) {
    for (const Vec3& q : l.points) {
      const Vec2 px = pixel_of(p.camera, p.viewport, q);
      if (px.x() < p.viewport.x || px.y() < p.viewport.y || px.x() > p.viewport.x + p.viewport.width ||
          px.y() > p.viewport.y + p.viewport.height) {
        return false;
      }
    }
  }
  return true;
}

TEST(CameraFitLoop, ALabelPlacementMovesIsFramedWhereItWent) {
  const DrawList list = hatched_square("a long label");
  // Fitted once at its preferred side, then placed: beyond the margin.
  {
    DrawList once = list;
    ASSERT_TRUE(fit_panel_to_content(once.panels[0], 1.0, kMargin));
    SeenFigure f = see_figure(once);
    place_labels(f);
    ASSERT_NE(f.list.panels[0].labels[0].placement, Anchor::left) << "the hatching sends it away";
    EXPECT_FALSE(inside_margins(f, 0, f.list.panels[0].labels[0])) << "the case the loop is for";
  }
  const std::vector<SeenFigure> seen = fit_and_place({list}, {PanelFit{kMargin, FitShare::none, 0}});
  ASSERT_EQ(seen.size(), 1u);
  const Label& l = seen[0].list.panels[0].labels[0];
  EXPECT_NE(l.placement, Anchor::left);
  EXPECT_TRUE(inside_margins(seen[0], 0, l)) << "framed at the side it was placed at";
  EXPECT_TRUE(strokes_inside(seen[0], 0));
  EXPECT_TRUE(seen[0].framing.empty());
  // Deterministic: the same figure gives the same camera.
  const std::vector<SeenFigure> again = fit_and_place({list}, {PanelFit{kMargin, FitShare::none, 0}});
  EXPECT_EQ(again[0].list.panels[0].camera.eye, seen[0].list.panels[0].camera.eye);
  EXPECT_EQ(again[0].list.panels[0].camera.ortho_height, seen[0].list.panels[0].camera.ortho_height);
}

TEST(CameraFitLoop, ALabelWiderThanThePanelIsNamedAndTheDrawingStaysWhole) {
  const DrawList list = hatched_square("a label far too long for the panel it is set in, longer still");
  ASSERT_GT(list.panels[0].labels[0].bitmap.width, list.width_px);
  const std::vector<SeenFigure> seen = fit_and_place({list}, {PanelFit{kMargin, FitShare::none, 0}});
  EXPECT_TRUE(strokes_inside(seen[0], 0)) << "the fit is not given up for the label";
  EXPECT_LT(seen[0].list.panels[0].camera.ortho_height, 5) << "framed, not left as written";
  ASSERT_EQ(seen[0].framing.size(), 1u);
  const FramingNote& n = seen[0].framing[0];
  EXPECT_EQ(n.object_id, 2);
  EXPECT_NE(n.message.find("a label far too long"), std::string::npos) << n.message;
  EXPECT_NE(n.message.find("a shorter label"), std::string::npos) << n.message;
  EXPECT_NE(n.message.find("mm) wider"), std::string::npos) << n.message;
}

// Three panels side by side, a segment of length 1, 2 and 3 in each.
DrawList three_panels() {
  DrawList list;
  list.width_px = 900;
  list.height_px = 300;
  list.dpi = 72;
  const std::vector<Viewport> vps = panel_grid(list.width_px, list.height_px, 3, 3);
  for (int k = 0; k < 3; ++k) {
    Panel p = full_image_panel(list, looking_down());
    p.viewport = vps[size_t(k)];
    Polyline l;
    l.points = {Vec3(0, 0, 0), Vec3(k + 1.0, 0.5 * (k + 1), 0)};
    l.width_pt = 1;
    p.polylines.push_back(l);
    list.panels.push_back(p);
  }
  return list;
}

// The length on screen of a unit vector in each panel.
std::vector<double> unit_lengths(const std::vector<SeenFigure>& seen) {
  std::vector<double> out;
  for (const Panel& p : seen[0].list.panels) {
    out.push_back((pixel_of(p.camera, p.viewport, Vec3(1, 0, 0)) - pixel_of(p.camera, p.viewport, Vec3::Zero())).norm());
  }
  return out;
}

TEST(CameraFitLoop, PanelsThatShareAScaleShowAUnitAtOneLength) {
  const DrawList list = three_panels();
  const auto fitted = [&](FitShare share) {
    return unit_lengths(fit_and_place({list}, std::vector<std::optional<PanelFit>>(3, PanelFit{kMargin, share, 0})));
  };
  const std::vector<double> own = fitted(FitShare::none), row = fitted(FitShare::row), all = fitted(FitShare::figure);
  EXPECT_GT(own[0], 2 * own[2]) << "each fitted alone, the shortest segment the largest";
  for (const auto& shared : {row, all}) {
    EXPECT_NEAR(shared[0], shared[2], 1e-6);
    EXPECT_NEAR(shared[1], shared[2], 1e-6);
    EXPECT_NEAR(shared[2], own[2], 1e-6) << "the scale of the panel that needs the smallest";
  }
  // Rows apart: a panel of another row keeps its own scale.
  std::vector<std::optional<PanelFit>> rows(3, PanelFit{kMargin, FitShare::row, 0});
  rows[0]->row = 1;
  const std::vector<double> split = unit_lengths(fit_and_place({list}, rows));
  EXPECT_NEAR(split[0], own[0], 1e-6);
  EXPECT_NEAR(split[1], split[2], 1e-6);
}

}  // namespace
}  // namespace geofig::draw
