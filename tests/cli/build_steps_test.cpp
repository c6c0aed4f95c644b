// render of a build (figure: {steps: N}): one PDF with a page per step, all
// of one box, numbered PNG and SVG files of one size, the beamer lines that
// show them, a crop that holds every step's content, and bad input in any
// step writing nothing.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "run_pdflatex.h"

namespace {

using namespace geofig_cli_test;

const std::string kDualBasisSteps = std::string(GEOFIG_SOURCE_DIR) + "/scenes/examples/dual-basis-steps.yaml";

TEST(BuildSteps, FiveStepsAreFivePagesOfOneBoxInOnePdf) {
  if (std::system("command -v pdfinfo >/dev/null 2>&1") != 0) GTEST_SKIP() << "pdfinfo (poppler-utils) is not installed";
  const fs::path dir = scratch("steps-pdf");
  const Outcome o = geofig("render " + kDualBasisSteps + " --format pdf -o " + dir.string());
  ASSERT_EQ(o.status, 0) << o.err;
  const fs::path pdf = dir / "dual-basis-steps.pdf";
  const auto sizes = page_sizes(pdf);
  ASSERT_EQ(sizes.size(), 5u);
  for (const auto& s : sizes) EXPECT_EQ(s, "384 x 288 pts");  // 1600x1200 px at 300 dpi, every page
  for (int k = 1; k <= 5; ++k) {
    const std::string line = "\\includegraphics<" + std::to_string(k) + ">[page=" + std::to_string(k) + "]{" + pdf.string() + "}\n";
    EXPECT_NE(o.out.find(line), std::string::npos) << line << " in\n" << o.out;
  }
  EXPECT_TRUE(pngs(dir).empty());
  EXPECT_EQ(distinct_pages(pdf, 20), 5u) << "each page is its own step";
}

// The lines render prints, pasted into a beamer frame, make a slide per step.
TEST(BuildSteps, ThePrintedLinesBuildABeamerFrameSlideBySlide) {
  if (!have("pdflatex") || !tex_has("beamer.cls")) {
    GTEST_SKIP() << "pdflatex with beamer is not installed (texlive-latex-recommended): the frame is not compiled";
  }
  const fs::path dir = scratch("steps-beamer");
  const Outcome o = geofig("render " + kDualBasisSteps + " --format pdf --width beamer-43 -o " + dir.string());
  ASSERT_EQ(o.status, 0) << o.err;
  const std::string lines = o.out.substr(o.out.find("\\includegraphics<1>"));
  std::ofstream(dir / "slides.tex") << "\\documentclass{beamer}\n\\begin{document}\n\\begin{frame}\n" << lines
                                    << "\\end{frame}\n\\end{document}\n";
  std::string console;
  ASSERT_TRUE(pdflatex(dir, "slides.tex", console)) << console;
  EXPECT_EQ(page_sizes(dir / "slides.pdf").size(), 5u) << "a slide per step";
  EXPECT_EQ(overfull_boxes(bytes(dir / "slides.log")), std::vector<std::string>{}) << "a beamer-43 build fits the frame";
}

TEST(BuildSteps, PngAndSvgAreAFilePerStepNamedByItsNumber) {
  const fs::path dir = scratch("steps-png");
  const Outcome o = geofig("render " + kDualBasisSteps + " --format png,svg --size 400x300 -o " + dir.string());
  ASSERT_EQ(o.status, 0) << o.err;
  EXPECT_EQ(pngs(dir), (std::vector<std::string>{"dual-basis-steps-1.png", "dual-basis-steps-2.png", "dual-basis-steps-3.png",
                                                 "dual-basis-steps-4.png", "dual-basis-steps-5.png"}));
  for (int k = 1; k <= 5; ++k) {
    const fs::path png = dir / ("dual-basis-steps-" + std::to_string(k) + ".png");
    EXPECT_EQ(png_size(png).width, 400u);
    EXPECT_EQ(png_size(png).height, 300u);
    EXPECT_TRUE(fs::exists(dir / ("dual-basis-steps-" + std::to_string(k) + ".svg")));
    EXPECT_NE(o.out.find("\\includegraphics<" + std::to_string(k) + ">{" + png.string() + "}"), std::string::npos) << o.out;
  }
  // -o FILE.png names the build's files after FILE.
  const Outcome one = geofig("render " + kDualBasisSteps + " --size 200x150 -o " + (dir / "slide.png").string());
  ASSERT_EQ(one.status, 0) << one.err;
  EXPECT_TRUE(fs::exists(dir / "slide-1.png") && fs::exists(dir / "slide-5.png"));
  EXPECT_FALSE(fs::exists(dir / "slide.png"));
}

TEST(BuildSteps, ACropHoldsWhatEveryStepDraws) {
  const fs::path dir = scratch("steps-crop");
  std::ofstream(dir / "grow.yaml") << "figure: {size: [600, 400], dpi: 100, crop: content, steps: 2}\n"
                                      "camera: {projection: orthographic, target: [0, 0, 0], height: 4}\n"
                                      "draw:\n"
                                      "  - {segment: [[-0.5, 0, 0], [0.5, 0, 0]]}\n"
                                      "  - {segment: [[-2, 1, 0], [2, 1, 0]], show: 2}\n";
  const Outcome o = geofig("render " + (dir / "grow.yaml").string() + " --format png,pdf -o " + dir.string());
  ASSERT_EQ(o.status, 0) << o.err;
  const PngSize a = png_size(dir / "grow-1.png"), b = png_size(dir / "grow-2.png");
  EXPECT_EQ(a.width, b.width);
  EXPECT_EQ(a.height, b.height);
  EXPECT_GT(a.width, 400u) << "the crop of step 2's longer segment, not step 1's alone (about 100 px)";
  if (std::system("command -v pdfinfo >/dev/null 2>&1") == 0) {
    const auto sizes = page_sizes(dir / "grow.pdf");
    ASSERT_EQ(sizes.size(), 2u);
    EXPECT_EQ(sizes[0], sizes[1]);
  }
}

TEST(BuildSteps, BadInputInAnyStepWritesNothing) {
  const fs::path dir = scratch("steps-bad");
  std::ofstream(dir / "bad.yaml") << "figure: {steps: 2}\n"
                                     "draw:\n"
                                     "  - {point: [0, 0, 0]}\n"
                                     "  - {point: [1, 0, 0], label: '\\alpah', show: 2}\n";  // read in step 2 only
  const Outcome o = geofig("render " + (dir / "bad.yaml").string() + " --format png,pdf -o " + (dir / "out").string());
  EXPECT_EQ(o.status, 1);
  EXPECT_NE(o.err.find("bad.yaml:4:32: error: label '\\alpah': unknown command \\alpah; did you mean \\alpha? (step 2)"), std::string::npos) << o.err;
  EXPECT_TRUE(!fs::exists(dir / "out") || fs::is_empty(dir / "out"));
}

TEST(BuildSteps, CheckComparesEveryStepWithItsOwnGolden) {
  const fs::path dir = scratch("steps-check");
  const Outcome o = geofig("check " + kDualBasisSteps + " --golden " + (dir / "golden").string() + " --report " +
                           (dir / "report").string());
  EXPECT_EQ(o.status, 1);
  for (int k = 1; k <= 5; ++k) {
    EXPECT_NE(o.out.find("FAIL dual-basis-steps-" + std::to_string(k) + ": no golden"), std::string::npos) << o.out;
  }
}

}  // namespace
