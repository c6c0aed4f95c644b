// Hostile input (the reproducers the fuzzers and users found, and their kind): each gets an error
// that names the limit, at its file:line:col, quickly and in bounded memory —
// never a stack overflow, a cast that is undefined behaviour, or a run whose
// cost grows without bound.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "figure/figure_drawlist.h"
#include "base/limits.h"
#include "scene/loader.h"

namespace geofig::scene {
namespace {

namespace fs = std::filesystem;

const fs::path kDir = fs::path(GEOFIG_BINARY_DIR) / "test-output" / "hostile";
const std::string kFile = (kDir / "bad.yaml").string();

// The formatted error of loading a scene and building its DrawList.
std::string refusal(const std::string& text) {
  fs::create_directories(kDir);
  try {
    const Figure f = load_scene_text(text, kFile);
    static const typeset::Typesetter t;
    figure::figure_to_drawlist(f, t);
  } catch (const SceneError& e) {
    return e.formatted();
  }
  return "accepted";
}

std::string repeat(const std::string& s, int n) {
  std::string out;
  for (int i = 0; i < n; ++i) out += s;
  return out;
}

bool has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

std::string point(const std::string& expression) { return "draw:\n  - point: \"" + expression + "\"\n"; }
std::string labelled(const std::string& label) { return "draw:\n  - point: [0, 0, 0]\n    label: '" + label + "'\n"; }

TEST(Hostile, DeeplyNestedExpressionsAreRefusedNotOverflowed) {
  for (const std::string& e : {"[" + repeat("(", 4000) + "1" + repeat(")", 4000) + ", 0, 0]",
                               "[" + repeat("-", 5000) + "1, 0, 0]",
                               "[" + repeat("abs(", 1500) + "1" + repeat(")", 1500) + ", 0, 0]",
                               "[" + repeat("2^", 3000) + "1, 0, 0]",
                               repeat("[", 3000) + "1" + repeat("]", 3000)}) {
    const std::string r = refusal(point(e));
    EXPECT_TRUE(has(r, "bad.yaml:2:")) << r.substr(0, 200);
    EXPECT_TRUE(has(r, "error: expression nested deeper than 200")) << r.substr(0, 200);
  }
  // Depth within the limit still evaluates.
  EXPECT_EQ(refusal(point("[" + repeat("(", 150) + "1" + repeat(")", 150) + ", 0, 0]")), "accepted");
}

TEST(Hostile, HugeExpressionsAreRefusedAndNotRepeated) {
  const std::string r = refusal(point("[" + repeat("-", 100000) + "1, 0, 0]"));
  EXPECT_TRUE(has(r, "error: expression is longer than 10000 characters")) << r.substr(0, 200);
  EXPECT_LT(r.size(), 400u) << "the message repeats the expression";
}

TEST(Hostile, DeeplyNestedLabelsAreRefused) {
  for (const std::string& l : {repeat("x^{", 100) + "x" + repeat("}", 100), repeat("{", 1000) + repeat("}", 1000),
                               repeat("\\frac{1}{", 100) + "x" + repeat("}", 100),
                               repeat("\\left(", 100) + "x" + repeat("\\right)", 100)}) {
    const std::string r = refusal(labelled(l));
    EXPECT_TRUE(has(r, "bad.yaml:3:")) << r.substr(0, 200);
    EXPECT_TRUE(has(r, "label nested deeper than 40")) << r.substr(0, 200);
    EXPECT_LT(r.size(), 400u) << "the message repeats the label";
  }
  EXPECT_EQ(refusal(labelled(repeat("x^{", 30) + "x" + repeat("}", 30))), "accepted");
}

TEST(Hostile, LongLabelsAreRefused) {
  for (const std::string& l : {std::string(1'000'000, 'x'), repeat("x^{", 10000) + repeat("}", 10000),
                               repeat("{", 50000), repeat("\\frac{1}{", 3000)}) {
    const std::string r = refusal(labelled(l));
    EXPECT_TRUE(has(r, "label is longer than 2000 characters")) << r.substr(0, 200);
    EXPECT_LT(r.size(), 400u);
  }
}

TEST(Hostile, ImageSizesAreComparedBeforeAnyConversion) {
  // 1.44e19 does not fit an integer: converting it would be undefined behaviour.
  EXPECT_EQ(refusal("figure: {size: [1.44e19, 10]}\n"),
            kFile + ":1:17: error: image size 1.44e+19 px is beyond the limit (1 to 16384 px, llvmpipe's largest target)");
  EXPECT_EQ(refusal("figure: {size: [\"1e300 cm\", 10]}\n").substr(kFile.size()), ":1:17: error: image size 1.1811e+302 px is beyond the limit (1 to 16384 px, llvmpipe's largest target)");
  EXPECT_EQ(refusal("figure: {size: [16384, 16384]}\n"),
            kFile + ":1:16: error: image of 16384x16384 px is beyond the limit of 67108864 pixels (8192x8192)");
}

TEST(Hostile, WholeNumbersAreCheckedAsDoubles) {
  EXPECT_EQ(refusal("figure: {columns: 1e19}\n"), kFile + ":1:19: error: columns (panels per row) is a whole number from 1 to 64");
  EXPECT_TRUE(has(refusal("draw:\n  - rotation_space: {diagram: sphere, samples: 1e300}\n"),
                  ":2:48: error: samples is a whole number from 2 to 64"));
}

TEST(Hostile, FrameCountsCannotOverflow) {
  const std::string segments = "animate:\n  segments:\n" + repeat("    - {frames: 100000}\n", 20) + "draw: []\n";
  EXPECT_EQ(refusal(segments), kFile + ":13:16: error: an animation has at most 1000000 frames in all its segments");
  EXPECT_EQ(refusal("animate: {frames: 4294967297}\ndraw: []\n"),
            kFile + ":1:19: error: frames is a whole number from 1 to 1000000");
  const std::string many = "animate:\n  segments:\n" + repeat("    - {frames: 1}\n", 1001) + "draw: []\n";
  EXPECT_EQ(refusal(many), kFile + ":3:5: error: an animation has at most 1000 segments");
}

TEST(Hostile, TooManyPanelsAndMarks) {
  EXPECT_EQ(refusal("panels:\n" + repeat("  - {draw: []}\n", 65)), kFile + ":2:3: error: a figure has at most 64 panels");
  // A CSV within its row limit, drawn again and again, passes the marks limit.
  fs::create_directories(kDir);
  {
    std::ofstream csv(kDir / "many.csv");
    csv << "px,py,pz\n";
    for (int i = 0; i < 60000; ++i) csv << "0.1,0.2,0.3\n";
  }
  const std::string r = refusal("draw:\n" + repeat("  - csv_points: {file: many.csv}\n", 4));
  EXPECT_EQ(r, kFile + ":5:5: error: the figure has more than the limit of 200000 marks (points, lines, arrows, surfaces, meshes, texts)");
}

TEST(Hostile, CsvRowsAndSizeAreLimited) {
  fs::create_directories(kDir);
  {
    std::ofstream csv(kDir / "rows.csv");
    csv << "px,py,pz\n";
    for (size_t i = 0; i <= base::kMaxCsvRows; ++i) csv << "0,0,0\n";
  }
  EXPECT_EQ(refusal("draw:\n  - csv_points: {file: rows.csv}\n"),
            kFile + ":2:24: error: " + (kDir / "rows.csv").string() + " has more than the limit of 100000 rows");
  // A sparse file: its size is read, its bytes never are.
  { std::ofstream(kDir / "huge.csv") << "px,py,pz\n"; }
  fs::resize_file(kDir / "huge.csv", 1ull << 30);
  EXPECT_EQ(refusal("draw:\n  - csv_points: {file: huge.csv}\n"),
            kFile + ":2:24: error: " + (kDir / "huge.csv").string() + " is larger than the limit of 32 MiB for a CSV file");
}

TEST(Hostile, MeshFileSizeIsCheckedBeforeReading) {
  fs::create_directories(kDir);
  { std::ofstream(kDir / "huge.obj") << "v 0 0 0\n"; }
  fs::resize_file(kDir / "huge.obj", 500ull << 20);  // sparse: 500 MB that assimp would read whole
  EXPECT_EQ(refusal("draw:\n  - mesh: {file: huge.obj}\n"),
            kFile + ":2:18: error: mesh " + (kDir / "huge.obj").string() + " is larger than the limit of 128 MiB");
}

TEST(Hostile, SceneFileSizeIsLimited) {
  fs::create_directories(kDir);
  const fs::path big = kDir / "big.yaml";
  { std::ofstream(big) << "draw: []\n"; }
  fs::resize_file(big, 5u << 20);
  try {
    parse_scene(big.string());
    ADD_FAILURE() << "a 5 MiB scene was read";
  } catch (const SceneError& e) {
    EXPECT_EQ(e.formatted(), big.string() + ": error: the scene file is larger than the limit of 4 MiB");
  }
}

TEST(Hostile, DeepYamlIsRefusedByYamlCppsGuard) {
  const std::string r = refusal("draw: " + repeat("[", 100000) + repeat("]", 100000) + "\n");
  EXPECT_TRUE(has(r, "error: not valid YAML: nested deeper than yaml-cpp's limit")) << r;
}

// Frame k of an animation draws a trail through frames 0..k. The points of
// earlier frames are kept, so evaluating frames in order costs each frame once
// (linear), and every point equals the point evaluated at its own frame.
TEST(Hostile, TrailsAreComputedIncrementally) {
  const std::string text =
      "animate: {frames: 400, params: {t: {from: 0, to: 4}}}\n"
      "params: {u: 0}\n"
      "let:\n  p: {point: [\"cos(t)\", \"sin(t)\", \"t/4 + u\"]}\n"
      "draw:\n  - trail: {point: p}\n";
  const SceneDocument doc = parse_scene_text(text, kFile);
  for (int k : {1, 2, 150, 399}) {  // (frame 0's trail is one point: no line yet)
    const Figure f = evaluate_scene(doc, {}, k);
    ASSERT_EQ(doc.trails->points.size(), 1u);
    EXPECT_EQ(doc.trails->points.begin()->second.size(), size_t(k) + 1) << "frames evaluated once each, up to k";
    const auto& line = f.panels[0].lines.at(0).points;
    ASSERT_EQ(line.size(), size_t(k) + 1);
    for (int j = 0; j <= k; j += 37) {
      const double t = doc.animation->params_at(j).at("t");
      EXPECT_NEAR((line[size_t(j)] - Vec3(std::cos(t), std::sin(t), t / 4)).norm(), 0.0, 1e-15);
    }
  }
  // Other overrides start afresh.
  evaluate_scene(doc, {{"u", 1.0}}, 3);
  EXPECT_EQ(doc.trails->points.begin()->second.size(), 4u);
}

}  // namespace
}  // namespace geofig::scene

namespace geofig::scene {
namespace {

// assimp aborts (its own ai_assert) on this OFF file, found by fuzz_mesh: it
// reads in a child process, so geofig reports it instead of crashing.
TEST(Hostile, AMeshThatCrashesAssimpIsAnError) {
  fs::create_directories(kDir);
  std::ofstream(kDir / "broken.off") << "OFF\n3 1 0\n3 0 1 2\n";
  const std::string r = refusal("draw:\n  - mesh: {file: broken.off}\n");
  EXPECT_EQ(r, kFile + ":2:18: error: cannot read mesh " + (kDir / "broken.off").string() +
                   ": the mesh reader (assimp) failed on it (signal 6)");
}

}  // namespace
}  // namespace geofig::scene
