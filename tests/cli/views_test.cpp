// Each panel is seen once and each kind of GL pass runs once per figure,
// whatever the formats: the counts GEOFIG_PROFILE prints, pinned. Counts, not
// times, so these tests mean the same on every machine.
#include <gtest/gtest.h>

#include <regex>

#include "run_geofig.h"

using namespace geofig_cli_test;

namespace {

struct Counts {
  long views = -1, fits = -1, raster = -1, surfaces = -1;
};

// Every "counts: …" line of a run's standard error, in order.
std::vector<Counts> counts_of(const std::string& err) {
  std::vector<Counts> out;
  const std::regex line(R"(counts: (\d+) views, (\d+) fit views, (\d+) raster passes, (\d+) surface passes)");
  for (auto it = std::sregex_iterator(err.begin(), err.end(), line); it != std::sregex_iterator(); ++it) {
    out.push_back({std::stol((*it)[1]), std::stol((*it)[2]), std::stol((*it)[3]), std::stol((*it)[4])});
  }
  return out;
}

// Two panels, the second framed by what it draws, with a glass plane and an
// opaque sphere: every kind of pass has work.
const char* kTwoPanels =
    "figure: {size: [600, 300], dpi: 100, crop: content}\n"
    "panels:\n"
    "  - camera: {elevation: 20, azimuth: 30, distance: 8}\n"
    "    draw:\n"
    "      - vector: [1, 0, 0]\n"
    "        label: 'a'\n"
    "      - sphere: {center: [0, 0, 0], radius: 0.5}\n"
    "  - camera: {elevation: 20, azimuth: 30, fit: content}\n"
    "    draw:\n"
    "      - plane: {span: [ex, ey]}\n"
    "        opacity: 0.3\n"
    "      - vector: [0, 0, 1]\n"
    "        label: 'b'\n";

}  // namespace

TEST(Views, OneViewPerPanelAndOneSetOfPassesPerKindWhateverTheFormats) {
  const fs::path d = scratch("views");
  std::ofstream(d / "two.yaml") << kTwoPanels;
  const std::string scene = (d / "two.yaml").string();
  const auto run = [&](const std::string& formats) {
    const Outcome o = geofig("render " + scene + " --format " + formats + " -o " + d.string(), "env -u CI GEOFIG_PROFILE=1");
    EXPECT_EQ(o.status, 0) << o.err;
    const auto c = counts_of(o.err);
    EXPECT_EQ(c.size(), 1u) << "one profile line for the figure, whatever its formats:\n" << o.err;
    return c.empty() ? Counts{} : c.front();
  };
  const Counts png = run("png");
  EXPECT_EQ(png.views, 2) << "one view per panel";
  EXPECT_EQ(png.fits, 1) << "the fitted panel is also seen once before its camera is known";
  EXPECT_EQ(png.raster, 1);
  EXPECT_EQ(png.surfaces, 0);
  const Counts all = run("png,pdf,svg");
  EXPECT_EQ(all.views, 2) << "the PDF and SVG draw the PNG's views";
  EXPECT_EQ(all.fits, 1);
  EXPECT_EQ(all.raster, 1) << "the vector pages take the PNG's crop box";
  EXPECT_EQ(all.surfaces, 1) << "PDF and SVG share one set of surface passes";
  const Counts vector_only = run("pdf,svg");
  EXPECT_EQ(vector_only.views, 2);
  EXPECT_EQ(vector_only.raster, 1) << "crop: content needs the raster's box, once";
  EXPECT_EQ(vector_only.surfaces, 1);
}

TEST(Views, CheckRunsEachKindOfPassOnceForAllItsFormats) {
  const fs::path d = scratch("views-check");
  std::ofstream(d / "two.yaml") << kTwoPanels;
  ASSERT_EQ(geofig("render " + (d / "two.yaml").string() + " -o " + (d / "golden").string()).status, 0);
  const Outcome o = geofig("check " + (d / "two.yaml").string() + " --golden " + (d / "golden").string() +
                               " --format png,pdf,svg --report " + (d / "report").string(),
                           "env -u CI GEOFIG_PROFILE=1");
  const auto c = counts_of(o.err);
  ASSERT_EQ(c.size(), 1u) << o.err;
  EXPECT_EQ(c[0].views, 2);
  EXPECT_EQ(c[0].raster, 1);
  EXPECT_EQ(c[0].surfaces, 1);
}

TEST(Views, EachFrameOfAnAnimationIsSeenOncePerPanel) {
  const fs::path d = scratch("views-animate");
  std::ofstream(d / "turn.yaml") << "figure: {size: [200, 150], dpi: 72}\n"
                                    "camera: {elevation: 20, azimuth: 30, distance: 6}\n"
                                    "animate: {frames: 3, params: {t: {from: 0, to: 1}}}\n"
                                    "draw:\n"
                                    "  - vector: [1, t, 0]\n";
  const Outcome o = geofig("animate " + (d / "turn.yaml").string() + " -o " + (d / "frames").string(),
                           "env -u CI GEOFIG_PROFILE=1");
  ASSERT_EQ(o.status, 0) << o.err;
  const auto c = counts_of(o.err);
  ASSERT_EQ(c.size(), 3u) << o.err;
  for (const Counts& f : c) {
    EXPECT_EQ(f.views, 1);
    EXPECT_EQ(f.raster, 1);
    EXPECT_EQ(f.surfaces, 0);
  }
}

// A figure too large for vector output is refused before anything is written,
// naming the limit; the same figure as a PNG alone is accepted.
TEST(Views, AFigureTooLargeForVectorOutputIsRefusedNamingTheLimit) {
  const fs::path d = scratch("views-large");
  std::ofstream(d / "big.yaml") << "figure: {size: [5000, 4000], dpi: 600}\ndraw:\n  - vector: [1, 0, 0]\n";
  const Outcome o = geofig("render " + (d / "big.yaml").string() + " --format png,pdf -o " + d.string());
  EXPECT_EQ(o.status, 1);
  EXPECT_NE(o.err.find("error: a PDF or SVG of 5000x4000 px is over the limit of 16777216 pixels (4096x4096)"),
            std::string::npos)
      << o.err;
  EXPECT_FALSE(fs::exists(d / "big.pdf"));
  EXPECT_FALSE(fs::exists(d / "big.png")) << "nothing of a refused figure is written";
}

// The process line names every fixed cost of a run outside the figure's own
// phases (names and counts, not times), once; and render, which ends without
// tearing down, still writes its file and its "->" line first.
TEST(Views, TheProcessProfileNamesTheCostsOutsideTheFigure) {
  const fs::path d = scratch("views-process");
  std::ofstream(d / "two.yaml") << kTwoPanels;
  std::ofstream(d / "one.yaml") << "figure: {size: [200, 150], dpi: 72}\ndraw:\n  - vector: [1, 0, 0]\n";
  const Outcome o = geofig("render " + (d / "two.yaml").string() + " " + (d / "one.yaml").string() + " -o " +
                               (d / "out").string(),
                           "env -u CI GEOFIG_PROFILE=1");
  ASSERT_EQ(o.status, 0) << o.err;
  const std::regex line(
      R"(geofig render: process profile: before main [0-9.]+ ms cpu, .*fonts [0-9.]+ ms.*load libOSMesa\.so\.8 [0-9.]+ ms.*)"
      R"(GL programs [0-9.]+ ms.*png encode [0-9.]+ ms \(2x\).*; since main [0-9.]+ ms wall, process [0-9.]+ ms cpu\n)");
  const auto lines = std::distance(std::sregex_iterator(o.err.begin(), o.err.end(), line), std::sregex_iterator());
  EXPECT_EQ(lines, 1) << o.err;
  EXPECT_TRUE(fs::exists(d / "out" / "two.png") && fs::exists(d / "out" / "one.png"));
  EXPECT_NE(o.out.find("one.yaml -> "), std::string::npos) << "printed before the quick exit:\n" << o.out;
  const Outcome quiet = geofig("render " + (d / "one.yaml").string() + " -o " + (d / "out").string(), "env -u CI -u GEOFIG_PROFILE");
  EXPECT_EQ(quiet.err.find("profile"), std::string::npos) << quiet.err;
}
