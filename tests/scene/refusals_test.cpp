// Bad input the scene language refuses: one test per refusal, each checking
// the message and the file:line:col it names.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "figure/figure_drawlist.h"
#include "scene/alt_text.h"
#include "scene/loader.h"
#include "scene_refusal.h"

namespace geofig::scene {
namespace {

const std::string kFile = std::string(GEOFIG_BINARY_DIR) + "/test-output/bad.yaml";

std::string refusal(const std::string& text) { return test::refusal(text, kFile); }

TEST(Refusal, UnknownObjectWithSuggestion) {
  EXPECT_EQ(refusal("let:\n  b: {basiz: [[1,0,0],[0,1,0],[0,0,1]]}\n"),
            kFile + ":2:7: error: unknown object 'basiz'; did you mean 'basis'?");
}

TEST(Refusal, UnknownItemAndField) {
  EXPECT_EQ(refusal("draw:\n  - vectr: [1, 0, 0]\n"), kFile + ":2:5: error: unknown item 'vectr'; did you mean 'vector'?");
  EXPECT_EQ(refusal("draw:\n  - vector: [1, 0, 0]\n    colour: red\n"),
            kFile + ":3:5: error: unknown field 'colour' in vector; did you mean 'color'?");
  EXPECT_EQ(refusal("figure: {sise: [10, 10]}\n"), kFile + ":1:10: error: unknown field 'sise' in figure; did you mean 'size'?");
}

TEST(Refusal, UndefinedName) {
  EXPECT_EQ(refusal("let:\n  beta: {basis: [[1,0,0],[0,1,0],[0,0,1]]}\ndraw:\n  - vector: beta.b1 + gamma.b2\n"),
            kFile + ":4:23: error: 'gamma' is not defined in 'beta.b1 + gamma.b2'");
}

TEST(Refusal, DependentBasisHasNoDual) {
  EXPECT_EQ(refusal("let:\n  b: {basis: [[1, 0, 0], [0, 1, 0], [1, 1, 0]]}\n  d: {dual_of: b}\n"),
            kFile + ":2:14: error: the vectors of the basis are not independent (rank 2 < 3), so it is not a basis");
}

TEST(Refusal, ParallelLinesHaveNoIntersection) {
  EXPECT_EQ(refusal("let:\n  p: {intersection: [{through: [0, 0], direction: [1, 1]}, {through: [0, 1], direction: [-2, -2]}]}\n"),
            kFile + ":2:21: error: the two lines are parallel: they do not meet in one point");
  EXPECT_EQ(refusal("let:\n  p: {intersection: [{through: [0, 0], direction: [1, 0]}]}\n"),
            kFile + ":2:21: error: intersection takes two lines, [{through, direction}, {through, direction}]");
}

TEST(Refusal, ColumnsAreAWholeNumber) {
  EXPECT_EQ(refusal("figure: {columns: 2.5}\n"), kFile + ":1:19: error: columns (panels per row) is a whole number from 1 to 64");
}

TEST(Refusal, ReflectionIsNoRotation) {
  EXPECT_EQ(refusal("let:\n  R: {rotation: {matrix: [[1, 0, 0], [0, 1, 0], [0, 0, -1]]}}\n"),
            kFile + ":2:26: error: not a rotation but a reflection: R^T R = I but det R = -1");
}

TEST(Refusal, NotOrthonormal) {
  const std::string e = refusal("let:\n  R: {rotation: {matrix: [[0.7071, -0.7071, 0], [0.7071, 0.7071, 0], [0, 0, 1]]}}\n");
  EXPECT_EQ(e.rfind(kFile + ":2:26: error: not a rotation: R^T R differs from I by", 0), 0u) << e;
}

TEST(Refusal, ZeroAxis) {
  EXPECT_EQ(refusal("let:\n  R: {rotation: {axis: [0, 0, 0], angle: 1}}\n"),
            kFile + ":2:24: error: the axis is the zero vector and has no direction");
}

TEST(Refusal, NotANumber) {
  EXPECT_EQ(refusal("draw:\n  - point: [1, .nan, 0]\n"), kFile + ":2:16: error: not a number in '.nan'");
  EXPECT_EQ(refusal("draw:\n  - point: [1, 1e999, 0]\n"), kFile + ":2:16: error: the number is not finite in '1e999'");
}

TEST(Refusal, MissingAndUnreadableMesh) {
  const std::string missing = refusal("draw:\n  - mesh: {file: no-such.obj}\n");
  EXPECT_NE(missing.find(":2:18: error: mesh file"), std::string::npos) << missing;
  EXPECT_NE(missing.find("does not exist"), std::string::npos) << missing;
  const auto dir = std::filesystem::path(GEOFIG_BINARY_DIR) / "test-output";
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "garbage.obj") << "this is not a mesh\n\x01\x02\x03";
  const std::string unreadable = refusal("draw:\n  - mesh: {file: garbage.obj}\n");
  EXPECT_NE(unreadable.find(":2:18: error: "), std::string::npos) << unreadable;
  EXPECT_NE(unreadable.find("garbage.obj"), std::string::npos) << unreadable;
}

TEST(Refusal, AbsurdImageSize) {
  EXPECT_EQ(refusal("figure: {size: [100000, 10]}\n"),
            kFile + ":1:17: error: image size 100000 px is beyond the limit (1 to 16384 px, llvmpipe's largest target)");
  EXPECT_EQ(refusal("figure: {size: [0, 10]}\n").find(":1:17: error: image size 0 px"), kFile.size());
}

TEST(Refusal, UnsupportedLabelCommand) {
  EXPECT_EQ(refusal("draw:\n  - vector: [1, 0, 0]\n    label: '\\vec{x} \\foo'\n"),
            kFile + ":3:21: error: label '\\vec{x} \\foo': unknown command \\foo");
  EXPECT_EQ(refusal("draw:\n  - vector: [1, 0, 0]\n    label: '\\vec{x'\n"),
            kFile + ":3:17: error: label '\\vec{x': unbalanced '{': no '}' closes it");
}

TEST(Refusal, StyleMacrosAreCheckedWhereTheyStand) {
  const std::string vector = "draw:\n  - vector: [1, 0, 0]\n    label: '\\norm{x} + \\fooo'\n";
  // A macro in a label expands; what is wrong after it is at its column in the label as written.
  EXPECT_EQ(refusal("figure: {style: {macros: '\\newcommand{\\norm}[1]{\\lVert #1\\rVert}'}}\n" + vector),
            kFile + ":4:24: error: label '\\norm{x} + \\fooo': unknown command \\fooo");
  // A bad definition at its column in the string, or its line in a block; a name defined twice at its entry.
  EXPECT_EQ(refusal("figure: {style: {macros: '\\newcommand{\\vec}{v}'}}\n"),
            kFile + ":1:39: error: \\vec is one of geofig's own commands; a macro needs a new name");
  EXPECT_EQ(refusal("figure:\n  style:\n    macros: |\n      \\newcommand{\\R}{\\mathbb{R}}\n      \\newcommand{\\f}[1]{#2}\n"),
            kFile + ":3:13: error: line 2 of the macros: \\f has 1 argument; '#2' is none of them");
  EXPECT_EQ(refusal("figure: {style: {macros: ['\\newcommand{\\R}{a}', '\\newcommand{\\R}{b}']}}\n"),
            kFile + ":1:49: error: \\R is defined twice");
  EXPECT_EQ(refusal("figure: {style: {macros: [{a: 1}]}}\n"),
            kFile + ":1:27: error: macros are \\newcommand definitions: a string, or a list of them");
}

TEST(Refusal, CameraFitIsContentAndChoosesWhatItFits) {
  const std::string draw = "draw:\n  - vector: [1, 0, 0]\n";
  EXPECT_EQ(refusal("camera: {fit: all}\n" + draw), kFile + ":1:15: error: fit is 'content' (the view fitted to what the panel draws), or {content, share: row} (or figure)");
  EXPECT_EQ(refusal("camera: {fit: {content, share: page}}\n" + draw),
            kFile + ":1:32: error: share is row (the panels of its row at one scale), figure (all of the figure's) or none");
  EXPECT_EQ(refusal("camera: {fit: {share: row}}\n" + draw),
            kFile + ":1:15: error: fit is 'content', or {content, share: row} (or figure): the views of panels compared at one scale");
  EXPECT_EQ(refusal("camera: {fit: content, distance: 7}\n" + draw),
            kFile + ":1:34: error: fit: content chooses the camera's distance; leave it out");
  EXPECT_EQ(refusal("camera: {projection: orthographic, fit: content, height: 3}\n" + draw),
            kFile + ":1:58: error: fit: content chooses the camera's height; leave it out");
  EXPECT_EQ(refusal("camera: {margin: 3mm}\n" + draw),
            kFile + ":1:18: error: margin is the space kept free at the panel's edges when the camera has fit: content");
  EXPECT_EQ(refusal("camera: {fit: content}\nanimate: {frames: 4, params: {t: {from: 0, to: 1}}}\n" + draw),
            kFile + ":1:15: error: fit: content would move the camera from frame to frame of the animation; give the view by hand");
}

TEST(Refusal, NotYaml) {
  const std::string e = refusal("draw: [1, 2\n");
  EXPECT_NE(e.find("error: not valid YAML"), std::string::npos) << e;
}

TEST(Refusal, UnquotedCommaInAFlowMap) {
  const std::string hint =
      "; YAML cut an expression at a comma here, as it does in an unquoted flow map {...} or list [...]: quote the whole "
      "expression, 'f(a, b)'";
  EXPECT_EQ(refusal("draw:\n  - for: {k: range(1, 7)}\n    draw:\n      - point: [k, 0]\n"),
            kFile + ":2:14: error: a loop's values are a list, range(n), range(a, b[, step]) or linspace(a, b, n)" + hint);
  EXPECT_EQ(refusal("draw:\n  - {vector: cross(ex, ey)}\n"), kFile + ":2:24: error: unknown field 'ey)' in vector" + hint);
  EXPECT_EQ(refusal("let:\n  v: {vector: cross(ex, ey)}\n"), kFile + ":2:6: error: an object is one kind with its arguments, e.g. {basis: [...]}" + hint);
}

TEST(Refusal, TabsAndIndentation) {
  EXPECT_EQ(refusal("let:\n\tb: {basis: [[1,0,0],[0,1,0],[0,0,1]]}\n"),
            kFile + ":2:1: error: a tab in the indentation: YAML indents with spaces only");
  EXPECT_EQ(refusal("let:\n  b: 1\n  \tc: 2\n"), kFile + ":3:3: error: a tab in the indentation: YAML indents with spaces only");
  EXPECT_EQ(refusal("draw:\n  - vector: [1, 0, 0]\n     color: red\n"),
            kFile + ":3:6: error: not valid YAML (end of map not found): line 3 is indented out of line with the entries "
                    "above it; the entries of one map or list start at the same column");
}

TEST(Refusal, PlacementListsItsValues) {
  EXPECT_EQ(refusal("draw:\n  - label: {text: x, placement: bottom}\n    at: origin\n"),
            kFile + ":2:33: error: unknown placement 'bottom' (auto, center, above, below, left, right, above_left, "
                    "above_right, below_left, below_right)");
}

TEST(Refusal, RotationSpellingsAreNoObjects) {
  EXPECT_EQ(refusal("let:\n  q: {quaternion: [1, 0, 0, 0]}\n"),
            kFile + ":2:7: error: unknown object 'quaternion'; a quaternion is a way to write a rotation: "
                    "{rotation: {quaternion: [q1, q2, q3, q4]}}");
  EXPECT_EQ(refusal("let:\n  M: {matrix: [[1, 0, 0], [0, 1, 0], [0, 0, 1]]}\n"),
            kFile + ":2:7: error: unknown object 'matrix'; a matrix is an expression, M: '[[1, 0, 0], [0, 1, 0], [0, 0, 1]]', "
                    "or a rotation's: {rotation: {matrix: [[...], [...], [...]]}}");
}

TEST(Refusal, UnknownUnitListsTheUnits) {
  EXPECT_EQ(refusal("figure: {size: ['5 furlongs', '4 cm']}\ndraw:\n  - point: origin\n"),
            kFile + ":1:17: error: unknown unit 'furlongs': a length is a number of pixels or a number with cm, mm, in, pt or px");
  EXPECT_NE(refusal("figure: {size: ['5 * wide', '4 cm']}\ndraw:\n  - point: origin\n").find("'wide' is not defined"),
            std::string::npos)
      << "an undefined name in an expression is no unit";
}

TEST(Refusal, RotationToleranceIsBounded) {
  EXPECT_EQ(refusal("let:\n  R: {rotation: {matrix: [[0, 0, 0], [0, 0, 0], [0, 0, 0]], tolerance: 10}}\n"),
            kFile + ":2:72: error: a rotation's tolerance is a number above 0 and at most 0.1");
  EXPECT_EQ(refusal("let:\n  R: {rotation: {matrix: [[0, 0, 0], [0, 0, 0], [0, 0, 0]], tolerance: 0.1}}\n"),
            kFile + ":2:26: error: not a rotation: R^T R differs from I by 1.73 (tolerance 0.1)");
}

TEST(Refusal, PointOffTheFramesPlane) {
  EXPECT_EQ(refusal("let:\n  F: {frame: {origin: [1, 2], basis: [[1, 0], [0, 1]]}}\n  c: {coordinates: {of: [1, 2, 5], in: F}}\n"),
            kFile + ":3:25: error: the point is off the plane z = 0 of the two-vector frame: it has no coordinates in it");
}

TEST(Refusal, DeterminantBeyondADouble) {
  EXPECT_EQ(refusal("let:\n  B: {basis: [[1e160, 0, 0], [0, 1e160, 0], [0, 0, 1e160]]}\n"),
            kFile + ":2:14: error: the determinant of the basis, about 1e480, is beyond the range of a number "
                    "(1e-308 to 1e308); scale its vectors");
  EXPECT_EQ(refusal("let:\n  B: {basis: [[1e-160, 0, 0], [0, 1e-160, 0], [0, 0, 1e-160]]}\n"),
            kFile + ":2:14: error: the determinant of the basis, about 1e-480, is beyond the range of a number "
                    "(1e-308 to 1e308); scale its vectors");
}

const std::string kDraw = "draw:\n  - point: origin\n";

TEST(Refusal, PageSizes) {
  const std::pair<std::string, std::string> cases[] = {
      {"figure: {size: [800, 600], width: 12cm}", ":1:35: error: a figure has size: [W, H] or width: (with or without height:), not both"},
      {"figure: {height: 8cm}", ":1:18: error: height is given with width: the width of the figure comes first"},
      {"figure: {width: a5-article}",
       ":1:17: error: unknown page width 'a5-article': a width is a length or one of a4-article, beamer-43 or beamer-169"},
      {"figure: {width: 12 furlongs}",
       ":1:17: error: unknown unit 'furlongs': a length is a number of pixels or a number with cm, mm, in, pt or px"},
      {"figure: {width: 2m, dpi: 300}", ":1:18: error: unexpected 'm' in '2m'"},
      {"figure: {width: 200cm, dpi: 300}",
       ":1:17: error: image size 23622 px is beyond the limit (1 to 16384 px, llvmpipe's largest target)"},
      {"figure: {width: 0cm}", ":1:17: error: image size 0 px is beyond the limit (1 to 16384 px, llvmpipe's largest target)"},
      {"figure: {width: 150cm, height: 140cm, dpi: 150}",
       ":1:17: error: image of 8858x8268 px is beyond the limit of 67108864 pixels (8192x8192)"},
      {"figure: {size: [800, 600], margin: 1mm}",
       ":1:36: error: margin is the space kept around the content when the figure has crop: content, or a width and no height"},
      {"figure: {width: 12cm}\nanimate: {frames: 2, params: {t: {from: 0, to: 1}}}",
       ":1:17: error: the figure takes its height from what it draws (a width with no height, or with crop: content), which "
       "would change from frame to frame; give width and height"},
  };
  for (const auto& [figure, message] : cases) EXPECT_EQ(refusal(figure + "\n" + kDraw), kFile + message) << figure;
  // A margin is fine with a width alone: the rows are cut to the content with it.
  EXPECT_NEAR(*load_scene_text("figure: {width: 12cm, margin: 1mm, dpi: 254}\n" + kDraw, kFile).crop_margin_px, 10, 1e-9);
}

TEST(Refusal, AltTextIsASentence) {
  EXPECT_EQ(refusal("figure: {alt: ''}\n" + kDraw),
            kFile + ":1:15: error: alt is a sentence saying what the figure shows, for a reader who cannot see it");
  EXPECT_EQ(refusal("figure: {alt: [a, b]}\n" + kDraw).find(":1:15: error: alt is a sentence"), kFile.size());
  EXPECT_EQ(refusal("panels:\n  - {alt: ' ', draw: [{point: origin}]}\n").find(":2:11: error: alt is a sentence"), kFile.size());
  const Figure f = load_scene_text("figure: {alt: 'Two points.', tags: off}\npanels:\n  - {alt: 'One.', draw: [{point: origin}]}\n"
                                   "  - {draw: [{point: origin}]}\n  - {tag: '(c)', alt: 'Three.', draw: [{point: origin}]}\n",
                                   kFile);
  EXPECT_EQ(alt_description(f), "Two points. Panel 1: One. (c) Three.");
  EXPECT_FALSE(lacks_alt_text(f));
  Figure bare = f;
  bare.alt.clear();
  EXPECT_TRUE(lacks_alt_text(bare));  // the second panel has no words
  bare.panels[1].alt = "Two.";
  EXPECT_FALSE(lacks_alt_text(bare));
}

}  // namespace
}  // namespace geofig::scene
