// Themes: the colours each gives ink, fills and paper, and what the
// colorblind theme adds where colour alone told things apart.
#include <gtest/gtest.h>

#include <cmath>

#include "figure/figure_drawlist.h"
#include "figure/theme.h"
#include "scene/loader.h"
#include "scene/style.h"

namespace geofig::figure {
namespace {

using draw::Rgba;
using scene::Theme;

Rgba rgba(const scene::Color& c) { return Rgba{c.r, c.g, c.b, c.a}; }
Rgba lecture(const char* name) { return rgba(scene::palette_color(name)); }

double contrast(const Rgba& a, const Rgba& b) { return contrast_ratio(a, b); }

TEST(Theme, ContrastRatioIsWcags) {
  EXPECT_NEAR(contrast(draw::kBlack, draw::kWhite), 21.0, 1e-9);
  EXPECT_NEAR(contrast(draw::kWhite, draw::kWhite), 1.0, 1e-9);
  EXPECT_NEAR(contrast(Rgba{0.5f, 0.5f, 0.5f, 1}, draw::kWhite), 3.98, 0.01);  // #808080 on white
}

TEST(Theme, LectureChangesNothing) {
  EXPECT_EQ(themed_paper(Theme::lecture, draw::kWhite), draw::kWhite);
  EXPECT_EQ(themed_ink(Theme::lecture, lecture("blue"), draw::kWhite), lecture("blue"));
  EXPECT_EQ(themed_fill(Theme::lecture, lecture("sky")), lecture("sky"));
}

TEST(Theme, DarkInkReadsOnTheDarkPaper) {
  const Rgba paper = themed_paper(Theme::dark, draw::kWhite);
  EXPECT_GT(contrast(paper, draw::kWhite), 15.0);
  // Another paper than the default white is the author's and stays.
  const Rgba beige{0.96f, 0.94f, 0.9f, 1};
  EXPECT_EQ(themed_paper(Theme::dark, beige), beige);
  // Black ink (and labels) turn near white.
  const Rgba ink = themed_ink(Theme::dark, draw::kBlack, paper);
  EXPECT_GT(ink.r, 0.9f);
  EXPECT_FLOAT_EQ(ink.r, ink.b);
  // Every palette colour reads at 4.5:1 at least, and keeps its hue (its largest channel stays largest).
  for (const auto& [name, c] : scene::lecture_style().palette) {
    const Rgba themed = themed_ink(Theme::dark, rgba(c), paper);
    EXPECT_GE(contrast(themed, paper), 4.5) << name;
    const Rgba o = rgba(c);
    if (o.b > o.r + 0.2f && o.b > o.g + 0.2f) {
      EXPECT_GT(themed.b, std::max(themed.r, themed.g)) << name;
    }
  }
  // Translucent ink stays translucent; fills keep their colour.
  EXPECT_FLOAT_EQ(themed_ink(Theme::dark, Rgba{0, 0, 0, 0.4f}, paper).a, 0.4f);
  EXPECT_EQ(themed_fill(Theme::dark, lecture("sky")), lecture("sky"));
}

TEST(Theme, PrintIsBlackInkAndGreyFills) {
  EXPECT_EQ(themed_ink(Theme::print, lecture("red"), draw::kWhite), draw::kBlack);
  EXPECT_EQ(themed_ink(Theme::print, lecture("blue"), draw::kWhite), draw::kBlack);
  const Rgba grey = themed_ink(Theme::print, lecture("grey"), draw::kWhite);
  EXPECT_FLOAT_EQ(grey.r, 0.45f);  // a light grey line darkened until it prints
  for (const char* fill : {"sky", "sand", "blue", "black", "white"}) {
    const Rgba f = themed_fill(Theme::print, lecture(fill));
    EXPECT_FLOAT_EQ(f.r, f.g) << fill;
    EXPECT_FLOAT_EQ(f.g, f.b) << fill;
    EXPECT_GE(f.r, 0.62f) << fill;
    EXPECT_LE(f.r, 0.90f + 1e-6f) << fill;
  }
  // Lighter fills stay lighter.
  EXPECT_GT(themed_fill(Theme::print, lecture("sand")).r, themed_fill(Theme::print, lecture("blue")).r);
}

TEST(Theme, ColorblindTakesOkabeIto) {
  const auto hex = [](const Rgba& c) {
    char s[8];
    std::snprintf(s, sizeof s, "%02x%02x%02x", int(std::lround(c.r * 255)), int(std::lround(c.g * 255)), int(std::lround(c.b * 255)));
    return std::string(s);
  };
  EXPECT_EQ(hex(themed_ink(Theme::colorblind, lecture("blue"), draw::kWhite)), "0072b2");
  EXPECT_EQ(hex(themed_ink(Theme::colorblind, lecture("red"), draw::kWhite)), "d55e00");
  EXPECT_EQ(hex(themed_ink(Theme::colorblind, lecture("green"), draw::kWhite)), "009e73");
  EXPECT_EQ(hex(themed_ink(Theme::colorblind, lecture("orange"), draw::kWhite)), "e69f00");
  EXPECT_EQ(hex(themed_fill(Theme::colorblind, lecture("sky"))), "56b4e9");
  EXPECT_EQ(themed_ink(Theme::colorblind, draw::kBlack, draw::kWhite), draw::kBlack);
  // A colour outside the palette goes to the Okabe-Ito colour nearest in hue.
  EXPECT_EQ(hex(themed_ink(Theme::colorblind, Rgba{0.9f, 0.85f, 0.2f, 1}, draw::kWhite)), "f0e442");
}

const typeset::Typesetter& setter() {
  static const typeset::Typesetter t;
  return t;
}

TEST(Theme, AFiguresDrawListTakesItsTheme) {
  const std::string draw = "draw:\n  - {vector: [1, 0, 0], label: 'v'}\n";
  const auto list = [&](const std::string& style) {
    return figure_to_drawlist(scene::load_scene_text(style + draw, "theme.yaml"), setter());
  };
  const draw::DrawList plain = list(""), dark = list("figure: {style: {theme: dark}}\n");
  EXPECT_EQ(plain.background, draw::kWhite);
  EXPECT_EQ(dark.background, themed_paper(Theme::dark, draw::kWhite));
  ASSERT_EQ(dark.panels.at(0).labels.size(), 1u);
  EXPECT_EQ(dark.panels[0].labels[0].color, themed_ink(Theme::dark, plain.panels[0].labels[0].color, dark.background));
  EXPECT_EQ(dark.panels[0].arrows.at(0).color, themed_ink(Theme::dark, plain.panels[0].arrows.at(0).color, dark.background));
}

TEST(Theme, ColorblindFrameAxesCarryTheirLetters) {
  const std::string draw = "draw:\n  - robot: {dh: standard, rows: [[1, 0, 0, 0]]}\n    frames: [0]\n    frame_labels: false\n";
  const auto letters = [&](const std::string& style) {
    const scene::Figure f = scene::load_scene_text(style + draw, "frames.yaml");
    std::vector<std::string> out;
    for (const auto& a : f.panels.at(0).arrows) {
      if (a.label) out.push_back(a.label->text);
    }
    return out;
  };
  EXPECT_EQ(letters(""), std::vector<std::string>{});
  EXPECT_EQ(letters("figure: {style: {theme: colorblind}}\n"), (std::vector<std::string>{"x", "y", "z"}));
}

TEST(Theme, AnUnknownThemeIsRefused) {
  try {
    (void)scene::load_scene_text("figure: {style: {theme: drak}}\ndraw: []\n", "t.yaml");
    FAIL() << "accepted";
  } catch (const scene::SceneError& e) {
    EXPECT_EQ(e.formatted(), "t.yaml:1:25: error: unknown theme 'drak' (lecture, dark, print or colorblind); did you mean 'dark'?");
  }
}

}  // namespace
}  // namespace geofig::figure
