// Panels tagged (a), (b), … by themselves, upright; a label's own size.
#include <gtest/gtest.h>

#include "figure/figure_drawlist.h"
#include "scene/loader.h"
#include "scene_refusal.h"

namespace geofig::scene {
namespace {

const std::string kFile = std::string(GEOFIG_BINARY_DIR) + "/test-output/tags.yaml";

std::vector<std::string> tags_of(const std::string& text) {
  std::vector<std::string> tags;
  for (const PanelSpec& p : load_scene_text(text, kFile).panels) tags.push_back(p.tag);
  return tags;
}

const std::string kThree = "panels:\n  - draw: [{point: origin}]\n  - draw: [{point: origin}]\n"
                           "  - {tag: '(z)', draw: [{point: origin}]}\n";

TEST(PanelTags, InOrderUnlessWrittenOrOff) {
  EXPECT_EQ(tags_of(kThree), (std::vector<std::string>{"(a)", "(b)", "(z)"}));
  EXPECT_EQ(tags_of("figure: {tags: off}\n" + kThree), (std::vector<std::string>{"", "", "(z)"}));
  EXPECT_EQ(tags_of("panels:\n  - {tag: '', draw: [{point: origin}]}\n  - draw: [{point: origin}]\n"),
            (std::vector<std::string>{"", "(b)"}));
  // One panel is the figure: no tag unless written.
  EXPECT_EQ(tags_of("panels:\n  - draw: [{point: origin}]\n"), (std::vector<std::string>{""}));
  EXPECT_EQ(test::refusal("figure: {tags: maybe}\n" + kThree, kFile),
            kFile + ":1:16: error: tags is on (the panels of a figure tagged (a), (b), …) or off");
}

// The tag is set as text, upright: its glyphs those of \text{(a)}, not of the math italic (a).
TEST(PanelTags, SetUpright) {
  static const typeset::Typesetter t;
  const draw::DrawList list = figure::figure_to_drawlist(load_scene_text(kThree, kFile), t);
  const draw::Label* tag = nullptr;
  for (const draw::Label& l : list.panels.at(0).labels) {
    if (l.in_pixels) tag = &l;
  }
  ASSERT_NE(tag, nullptr);
  EXPECT_EQ(tag->text, "(a)");
  const draw::DrawList upright = figure::figure_to_drawlist(
      load_scene_text("draw:\n  - {label: '\\text{(a)}', at: origin}\n  - {label: '(a)', at: ex}\n", kFile), t);
  const auto& labels = upright.panels.at(0).labels;
  ASSERT_EQ(labels.size(), 2u);
  EXPECT_EQ(tag->bitmap.coverage, labels[0].bitmap.coverage);
  EXPECT_NE(tag->bitmap.coverage, labels[1].bitmap.coverage);
}

TEST(LabelSize, ALabelTakesASizeOfItsOwn) {
  static const typeset::Typesetter t;
  const draw::DrawList list = figure::figure_to_drawlist(
      load_scene_text("figure: {dpi: 300}\ndraw:\n  - {point: origin, label: {text: x, size: 22pt}}\n"
                      "  - {point: ex, label: x}\n  - {point: ey, label: {text: x, size: 5.5}}\n",
                      kFile),
      t);
  const auto& labels = list.panels.at(0).labels;
  ASSERT_EQ(labels.size(), 3u);
  // Twice and half the style's 11 pt: the ink scales with the size.
  EXPECT_NEAR(double(labels[0].bitmap.height) / labels[1].bitmap.height, 2.0, 0.3);
  EXPECT_NEAR(double(labels[2].bitmap.height) / labels[1].bitmap.height, 0.5, 0.15);
  EXPECT_EQ(test::refusal("draw:\n  - {point: origin, label: {text: x, size: 12px}}\n", kFile),
            kFile + ":2:44: error: a label's size is a length on the page from 2 to 200 pt: 8, 8pt, 3 mm");
  EXPECT_EQ(test::refusal("draw:\n  - {point: origin, label: {text: x, size: 500}}\n", kFile),
            kFile + ":2:44: error: a label's size is a length on the page from 2 to 200 pt: 8, 8pt, 3 mm");
}

}  // namespace
}  // namespace geofig::scene
