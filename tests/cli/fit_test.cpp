// camera: {fit: content} on scenes made for it: a printed label more than
// half the panel wide is framed beside the drawing and lints clean; a label
// no framing shows whole is named, at its item's place, with what would fit;
// fit: {content, share: …} is read, and a bad share is refused at its place.
#include <gtest/gtest.h>

#include "run_geofig.h"

using namespace geofig_cli_test;

namespace {

const char* kWideLabel =
    "figure: {size: [800, 700], dpi: 200}\n"
    "camera: {elevation: 25, azimuth: -60, fov: 30, fit: content}\n"
    "let:\n"
    "  b: {basis: [[1, 0, 0], [0.3, 1, 0], [0, 0.2, 1]]}\n"
    "  x: {vector: 1.23 * b.b1 + 0.8 * b.b2 + 0.5 * b.b3}\n"
    "draw:\n"
    "  - basis: b\n"
    "    labels: ['\\vec{b}_1', '\\vec{b}_2', '\\vec{b}_3']\n"
    "  - vector: x\n"
    "    label: {text: '\\vec{x} = 1.23\\,\\vec{b}_1 + 0.80\\,\\vec{b}_2 + 0.50\\,\\vec{b}_3', placement: right}\n";

// A label no framing of its little panel shows whole: `figure` adds to the
// figure's keys, `label` to the label's lines.
std::string too_wide_label(const std::string& figure, const std::string& label) {
  return "figure: {size: [250, 200], dpi: 100" + figure + "}\n"
         "camera: {projection: orthographic, fit: content}\n"
         "draw:\n"
         "  - segment: [[0, 0, 0], [1, 0, 0]]\n"
         "  - label: 'a label far wider than the whole of its little panel, wider still'\n"
         "    at: [1, 0, 0]\n"
         "    placement: right\n" + label;
}

}  // namespace

TEST(Fit, APrintedLabelMoreThanHalfThePanelWideIsFramedBesideTheDrawing) {
  const fs::path d = scratch("fit-wide");
  std::ofstream(d / "wide.yaml") << kWideLabel;
  const Outcome lint = geofig("lint " + (d / "wide.yaml").string());
  EXPECT_EQ(lint.status, 0) << lint.out << lint.err;
  EXPECT_EQ(lint.out, "") << "not on b3, not clipped";
  const Outcome render = geofig("render " + (d / "wide.yaml").string() + " -o " + d.string());
  EXPECT_EQ(render.status, 0) << render.err;
  EXPECT_EQ(render.err.find("warning"), std::string::npos) << render.err;
}

TEST(Fit, ALabelNoFramingShowsIsNamedWithWhatWouldFit) {
  const fs::path d = scratch("fit-none");
  std::ofstream(d / "none.yaml") << too_wide_label("", "");
  const Outcome lint = geofig("lint " + (d / "none.yaml").string());
  EXPECT_EQ(lint.status, 1);
  EXPECT_NE(lint.out.find("none.yaml:5:12: warning: label 'a label far wider"), std::string::npos) << lint.out;
  EXPECT_NE(lint.out.find("a shorter label, or a panel "), std::string::npos) << lint.out;
  EXPECT_EQ(lint.out.find("segment at"), std::string::npos) << "the drawing is not cut for the label:\n" << lint.out;
  const Outcome render = geofig("render " + (d / "none.yaml").string() + " -o " + d.string());
  EXPECT_EQ(render.status, 0) << render.err;
  EXPECT_NE(render.err.find("none.yaml:5:12: warning: label 'a label far wider"), std::string::npos) << render.err;
  // One finding for the label, the one that says what would fit.
  EXPECT_EQ(lint.out.find("is clipped"), std::string::npos) << lint.out;
  EXPECT_EQ(render.err.find("is clipped"), std::string::npos) << render.err;
}

// A build's steps share one framing: render says what no framing shows as lint
// does, once, in the first step that shows the label (not once per step).
TEST(Fit, ABuildsRenderSaysWhatNoFramingShowsOnceAsLintDoes) {
  const fs::path d = scratch("fit-steps");
  std::ofstream(d / "steps.yaml") << too_wide_label(", steps: 3", "    show: 2-\n");
  const std::string note = "steps.yaml:5:12: warning: label 'a label far wider";
  const Outcome lint = geofig("lint " + (d / "steps.yaml").string());
  EXPECT_EQ(lint.status, 1);
  const size_t at = lint.out.find(note);
  ASSERT_NE(at, std::string::npos) << lint.out;
  EXPECT_EQ(lint.out.find(note, at + 1), std::string::npos) << "once:\n" << lint.out;
  EXPECT_EQ(lint.out.find("is clipped"), std::string::npos) << lint.out;
  const Outcome render = geofig("render " + (d / "steps.yaml").string() + " -o " + d.string());
  EXPECT_EQ(render.status, 0) << render.err;
  const size_t said = render.err.find(note);
  ASSERT_NE(said, std::string::npos) << render.err;
  EXPECT_EQ(render.err.find(note, said + 1), std::string::npos) << "once:\n" << render.err;
  EXPECT_NE(render.err.find("(step 2)", said), std::string::npos) << render.err;
  EXPECT_EQ(render.err.find("is clipped"), std::string::npos) << render.err;
}

TEST(Fit, ShareIsRowOrFigureAndAnythingElseIsRefusedAtItsPlace) {
  const fs::path d = scratch("fit-share");
  const auto scene = [&](const std::string& name, const std::string& fit) {
    std::ofstream(d / (name + ".yaml")) << "figure: {size: [600, 300], dpi: 100}\n"
                                           "panels:\n"
                                           "  - camera: {projection: orthographic, fit: " << fit << "}\n"
                                           "    draw: [{segment: [[0, 0, 0], [1, 0, 0]]}]\n"
                                           "  - camera: {projection: orthographic, fit: " << fit << "}\n"
                                           "    draw: [{segment: [[0, 0, 0], [2, 0, 0]]}]\n";
    return geofig("render " + (d / (name + ".yaml")).string() + " -o " + d.string());
  };
  EXPECT_EQ(scene("row", "{content, share: row}").status, 0);
  EXPECT_EQ(scene("figure", "{content, share: figure}").status, 0);
  const Outcome bad = scene("bad", "{content, share: page}");
  EXPECT_NE(bad.status, 0);
  EXPECT_NE(bad.err.find("bad.yaml:3:62: error: share is row"), std::string::npos) << bad.err;
}
