// A figure's style beyond the lecture defaults: the font labels are set in
// (style: {font: …}), and a course's style file (style: FILE) whose keys the
// scene's own override, refused at file:line:col in whichever file is wrong.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "figure/figure_drawlist.h"
#include "scene/loader.h"
#include "scene_refusal.h"

namespace geofig::scene {
namespace {

const std::filesystem::path kDir = std::filesystem::path(GEOFIG_BINARY_DIR) / "test-output" / "style-file";

const typeset::Typesetter& setter() {
  static const typeset::Typesetter t;
  return t;
}

// Writes `text` to kDir/name and returns its path.
std::string write(const std::string& name, const std::string& text) {
  std::filesystem::create_directories(kDir);
  const auto path = kDir / name;
  std::ofstream(path) << text;
  return path.string();
}

const std::string kDraw = "draw:\n  - point: [0, 0, 0]\n    label: 'x^2_i'\n";

draw::LabelBitmap first_label(const Figure& f) {
  const draw::DrawList list = figure::figure_to_drawlist(f, setter());
  return list.panels.at(0).labels.at(0).bitmap;
}

TEST(StyleFont, ALabelInPagellaGetsPagellasBoxes) {
  // Placement, lint and fit take the label's typeset bitmap: in pagella it is
  // pagella's, not Latin Modern's with another font's ink.
  const Figure lm = load_scene_text(kDraw, (kDir / "a.yaml").string());
  const Figure pg = load_scene_text("figure: {style: {font: pagella}}\n" + kDraw, (kDir / "a.yaml").string());
  ASSERT_TRUE(pg.style.font);
  EXPECT_EQ(pg.style.font->name, "pagella");
  const draw::LabelBitmap a = first_label(lm), b = first_label(pg);
  auto set = setter().typeset("x^2_i", pg.style.label_pt, pg.dpi, nullptr, &*pg.style.font);
  ASSERT_TRUE(std::holds_alternative<typeset::Typeset>(set));
  const typeset::Bitmap& expected = std::get<typeset::Typeset>(set).bitmap;
  EXPECT_EQ(b.width, expected.width);
  EXPECT_EQ(b.height, expected.height);
  EXPECT_EQ(b.baseline, expected.baseline);
  EXPECT_EQ(b.coverage, expected.coverage);
  EXPECT_NE(a.width, b.width);
}

TEST(StyleFont, AnUnknownOrUnusableFontIsRefusedWhereItStands) {
  const std::string file = (kDir / "bad.yaml").string();
  EXPECT_EQ(test::refusal("figure: {style: {font: palatino}}\n" + kDraw, file),
            file + ":1:24: error: unknown font 'palatino' (choose latin-modern, pagella, termes, bonum, schola, dejavu, "
                   "sans, or give the path of an .otf or .ttf math font)");
  EXPECT_EQ(test::refusal("figure: {style: {font: fonts/none.otf}}\n" + kDraw, file),
            file + ":1:24: error: font file " + (kDir / "fonts/none.otf").string() + " not found");
  const std::string text_font = typeset::default_font().text.string();  // Latin Modern Roman: no MATH table
  EXPECT_EQ(test::refusal("figure: {style: {font: " + text_font + "}}\n" + kDraw, file),
            file + ":1:24: error: font " + text_font +
                " has no MATH table, which labels are set with (its constants, size variants and assemblies): "
                "choose an OpenType math font, such as those `font:` names");
}

TEST(StyleFile, TheScenesKeysOverrideTheFiles) {
  const std::string course = write("course.yaml",
                                   "# the course's style\n"
                                   "font: termes\n"
                                   "label: 9\n"
                                   "stroke: 1.2\n"
                                   "background: '#fdf6e3'\n"
                                   "palette: {navy: '#1d3557', accent: navy}\n"
                                   "macros: '\\newcommand{\\R}{\\mathbb{R}}'\n");
  const std::string scene = write("fig.yaml", "figure: {style: course.yaml}\n"
                                              "draw:\n  - point: [0, 0, 0]\n    color: accent\n    label: '\\R^3'\n");
  const Figure f = load_scene(scene);
  ASSERT_TRUE(f.style.font);
  EXPECT_EQ(f.style.font->name, "termes");
  EXPECT_EQ(f.style.label_pt, 9);
  EXPECT_EQ(f.style.stroke_pt, 1.2);
  EXPECT_NEAR(f.background.r, 0xfd / 255.0, 1e-6);
  EXPECT_NE(f.style.macros.find("\\R"), std::string::npos);
  // The style file is one of the files the figure is made from (depfiles, watch, resume keys).
  EXPECT_NE(std::find(f.loaded_files.begin(), f.loaded_files.end(), course), f.loaded_files.end());
  // The scene's own keys win, and figure: background over the style's.
  const std::string over = write("over.yaml", "figure:\n  background: white\n  style: {file: course.yaml, label: 12, font: pagella}\n" + kDraw);
  const Figure g = load_scene(over);
  EXPECT_EQ(g.style.label_pt, 12);
  EXPECT_EQ(g.style.stroke_pt, 1.2);
  EXPECT_EQ(g.style.font->name, "pagella");
  EXPECT_EQ(g.background.r, 1.0);
  // The style's colours name the scene's items' colours.
  const std::string uses = write("uses.yaml", "figure: {style: course.yaml}\ndraw:\n  - vector: [1, 0, 0]\n    color: navy\n");
  EXPECT_NO_THROW(load_scene(uses));
}

// A course that shows hidden lines faded, not dashed, says so once: every
// item without a hidden: of its own takes the style's, one with one keeps it.
TEST(StyleFile, ItsHiddenStyleIsEveryItemsThatGivesNone) {
  write("faded.yaml", "hidden: faded\n");
  const Figure f = load_scene(write("hidden.yaml", "figure: {style: faded.yaml}\n"
                                                   "draw:\n"
                                                   "  - segment: [[0, 0, 0], [1, 0, 0]]\n"
                                                   "  - segment: [[0, 1, 0], [1, 1, 0]]\n"
                                                   "    hidden: dashed\n"
                                                   "  - vector: [0, 0, 1]\n"));
  ASSERT_EQ(f.style.hidden, HiddenStyle::faded);
  const PanelSpec& p = f.panels.at(0);
  EXPECT_EQ(p.lines.at(0).hidden, HiddenStyle::faded);
  EXPECT_EQ(p.lines.at(1).hidden, HiddenStyle::dashed);
  EXPECT_EQ(p.arrows.at(0).hidden, HiddenStyle::faded);
  // Without it, each kind keeps its own: a segment dashed.
  EXPECT_EQ(load_scene(write("plain.yaml", "draw:\n  - segment: [[0, 0, 0], [1, 0, 0]]\n")).panels.at(0).lines.at(0).hidden,
            HiddenStyle::dashed);
}

TEST(StyleFile, ItsMistakesAreReportedInIt) {
  const std::string scene = (kDir / "uses-bad.yaml").string();
  const auto refused = [&](const std::string& style) {
    write("bad-style.yaml", style);
    return test::refusal("figure: {style: bad-style.yaml}\n" + kDraw, scene);
  };
  const std::string style = (kDir / "bad-style.yaml").string();
  EXPECT_EQ(refused("label: 9\nfont: palatin\n"),
            style + ":2:7: error: unknown font 'palatin' (choose latin-modern, pagella, termes, bonum, schola, dejavu, "
                    "sans, or give the path of an .otf or .ttf math font)");
  EXPECT_EQ(refused("lable: 9\n"), style + ":1:1: error: unknown field 'lable' in the style file; did you mean 'label'?");
  EXPECT_EQ(refused("palette: {navy: '#1d35'}\n"), style + ":1:17: error: '#1d35' is not a colour (#rrggbb or #rrggbbaa)");
  EXPECT_EQ(refused("macros: |\n  \\newcommand{\\R}{\\mathbb{R}}\n  \\newcommand{\\f}[1]{#2}\n"),
            style + ":1:9: error: line 2 of the macros: \\f has 1 argument; '#2' is none of them");
  EXPECT_EQ(refused("label: [9\n"), style + ":2:1: error: not valid YAML: end of sequence flow not found");
  EXPECT_EQ(refused("- 9\n"), style + ":1:1: error: a style file is a map of style keys (label, font, palette, macros …)");
  // A style file that is not there is the scene's mistake.
  EXPECT_EQ(test::refusal("figure: {style: nowhere.yaml}\n" + kDraw, scene),
            scene + ":1:17: error: style file " + (kDir / "nowhere.yaml").string() + " not found");
}

}  // namespace
}  // namespace geofig::scene
