// Figures sized for the page: a width with a unit or a named page width gives
// a PDF whose MediaBox is that wide (read by poppler's pdfinfo) and a PNG
// whose pHYs chunk says the same size; the height comes from the content.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <optional>

#include "run_geofig.h"

namespace {

using namespace geofig_cli_test;

const std::string kDualBasis = std::string(GEOFIG_SOURCE_DIR) + "/scenes/dual-basis.yaml";

// A scene drawing a wide, flat row of points: its content is far wider than 4:3.
fs::path wide_scene(const fs::path& dir, const std::string& figure) {
  const fs::path p = dir / "wide.yaml";
  std::ofstream(p) << figure << "\ncamera: {elevation: 30, azimuth: -90, fit: content}\n"
                   << "draw:\n  - segment: [[0, 0, 0], [8, 0, 0]]\n  - point: [0, 0, 0]\n  - point: [8, 0, 0]\n";
  return p;
}

struct PageBox {
  double width_pt = 0, height_pt = 0;
};
std::optional<PageBox> pdf_page(const fs::path& pdf) {
  const std::string cmd = "pdfinfo -box " + pdf.string() + " 2>/dev/null | grep '^MediaBox'";
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return std::nullopt;
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  const int n = std::fscanf(p, "MediaBox: %lf %lf %lf %lf", &x0, &y0, &x1, &y1);
  pclose(p);
  if (n != 4) return std::nullopt;
  return PageBox{x1 - x0, y1 - y0};
}

constexpr double kPointsPerCm = 72 / 2.54;

TEST(Page, AWidthInCentimetresIsThePdfsMediaBoxAndThePngsPhys) {
  if (std::system("command -v pdfinfo >/dev/null 2>&1") != 0) GTEST_SKIP() << "pdfinfo (poppler-utils) is not installed";
  const fs::path dir = scratch("page-width");
  const fs::path scene = wide_scene(dir, "figure: {width: 12cm, dpi: 300}");
  const Outcome o = geofig("render " + scene.string() + " --format pdf,png -o " + dir.string());
  ASSERT_EQ(o.status, 0) << o.err;
  const auto page = pdf_page(dir / "wide.pdf");
  ASSERT_TRUE(page);
  // Whole pixels at the dpi: within half a pixel (0.12 pt at 300 dpi) of 12 cm.
  EXPECT_NEAR(page->width_pt, 12 * kPointsPerCm, 0.5 * 72 / 300.0) << page->width_pt;
  const PngSize png = png_size(dir / "wide.png");
  EXPECT_EQ(png.width, 1417u);
  EXPECT_EQ(png.per_metre_x, 11811u);  // 300 dpi
  EXPECT_NEAR(png.width / double(png.per_metre_x) * 100, 12, 0.5 / 118.11);
  // The same page in both: the PNG's pixels at its pHYs are the PDF's points.
  EXPECT_NEAR(png.height / double(png.per_metre_y) / 0.0254 * 72, page->height_pt, 72 / 300.0);
  // The height from the content: a flat row of points needs far less than a 4:3 canvas.
  EXPECT_LT(png.height, 1417u / 3) << png.height;
  EXPECT_GT(png.height, 20u);
}

TEST(Page, NamedWidthsAndTheCommandLine) {
  if (std::system("command -v pdfinfo >/dev/null 2>&1") != 0) GTEST_SKIP() << "pdfinfo (poppler-utils) is not installed";
  const fs::path dir = scratch("page-named");
  const fs::path scene = wide_scene(dir, "figure: {width: a4-article, dpi: 300}");
  ASSERT_EQ(geofig("render " + scene.string() + " -o " + (dir / "a4.pdf").string()).status, 0);
  EXPECT_NEAR(pdf_page(dir / "a4.pdf")->width_pt, 360 / 72.27 * 72, 0.5 * 72 / 300.0);  // \textwidth, 360 TeX pt
  // --width overrides the scene's size, the height again from the content.
  Outcome o = geofig("render " + kDualBasis + " --width beamer-169 --dpi 150 -o " + (dir / "b.pdf").string());
  ASSERT_EQ(o.status, 0) << o.err;
  EXPECT_NEAR(pdf_page(dir / "b.pdf")->width_pt, 14 * kPointsPerCm, 0.5 * 72 / 150.0);
  // --size with units: both sides; a length keeps its size at another --dpi.
  for (const char* dpi : {"100", "200"}) {
    o = geofig("render " + kDualBasis + " --size 12cmx8cm --dpi " + dpi + " -o " + (dir / "s.pdf").string());
    ASSERT_EQ(o.status, 0) << o.err;
    const auto page = pdf_page(dir / "s.pdf");
    EXPECT_NEAR(page->width_pt, 12 * kPointsPerCm, 0.5 * 72 / 100.0) << dpi;
    EXPECT_NEAR(page->height_pt, 8 * kPointsPerCm, 0.5 * 72 / 100.0) << dpi;
  }
  // A size in units in the scene keeps its size too when --dpi changes.
  const fs::path sized = dir / "sized.yaml";
  std::ofstream(sized) << "figure: {size: ['8 cm', '6 cm'], dpi: 300}\ndraw:\n  - point: [0, 0, 0]\n";
  ASSERT_EQ(geofig("render " + sized.string() + " --dpi 100 -o " + (dir / "sized.png").string()).status, 0);
  EXPECT_EQ(png_size(dir / "sized.png").width, 315u);  // 8 / 2.54 * 100
}

TEST(Page, BadSizesAreRefusedAndWriteNothing) {
  const fs::path dir = scratch("page-bad");
  const fs::path out = dir / "x.pdf";
  const std::pair<const char*, const char*> cases[] = {
      {"--size 12cmx", "geofig render: error: --size 12cmx is not WxH"},
      {"--size 12furlongsx8cm", "geofig render: error: --size 12furlongsx8cm is not WxH"},
      {"--size 0x10", "geofig render: error: --size 0x10 is not WxH"},
      {"--width a5-article", "geofig render: error: --width a5-article is not a width: pixels, a length with a unit "
                             "(cm, mm, in, pt or px), or a4-article, beamer-43 or beamer-169"},
      {"--width -3cm", "geofig render: error: --width -3cm is not a width"},
      {"--width 12cm --size 10x10", "geofig render: error: --size and --width both give the figure's width; give one"},
      {"--width 200cm --dpi 300", "dual-basis.yaml: error: --width 200cm at 300 dpi: image size 23622 px is beyond the limit"},
      {"--size 100cmx100cm --dpi 300", "dual-basis.yaml: error: --size 100cmx100cm at 300 dpi: image of 11811x11811 px is beyond"},
  };
  for (const auto& [options, message] : cases) {
    const Outcome o = geofig("render " + kDualBasis + " " + options + " -o " + out.string());
    EXPECT_EQ(o.status, 1) << options;
    EXPECT_NE(o.err.find(message), std::string::npos) << options << ": " << o.err;
    EXPECT_FALSE(fs::exists(out)) << options;
  }
  const Outcome anim = geofig("animate " + std::string(GEOFIG_SOURCE_DIR) + "/scenes/anim-euler-disc.yaml --width 12cm -o " +
                              dir.string());
  EXPECT_EQ(anim.status, 1);
  EXPECT_NE(anim.err.find("geofig animate: error: --width takes each frame's height from what it draws"), std::string::npos)
      << anim.err;
  EXPECT_TRUE(pngs(dir).empty());
}

}  // namespace
