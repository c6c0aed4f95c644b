// The geofig command as a user runs it: exit codes, messages, and no file
// written or overwritten on bad input.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "run_geofig.h"

namespace {

using namespace geofig_cli_test;

TEST(Cli, RendersAScene) {
  const fs::path out = scratch("render");
  const Outcome r = geofig("render " + std::string(GEOFIG_SOURCE_DIR) + "/scenes/dual-basis.yaml -o " + out.string());
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(fs::exists(out / "dual-basis.png"));
}

TEST(Cli, BadInputWritesNothingAndKeepsTheOldFile) {
  const fs::path out = scratch("bad");
  const fs::path scene = out / "broken.yaml";
  std::ofstream(scene) << "let:\n  b: {basis: [[1, 0, 0], [2, 0, 0], [0, 0, 1]]}\ndraw:\n  - basis: b\n";
  std::ofstream(out / "broken.png") << "the previous figure";
  const Outcome r = geofig("render " + scene.string() + " -o " + out.string());
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find(scene.string() + ":2:14: error: the vectors of the basis are not independent"), std::string::npos)
      << r.err;
  std::ifstream in(out / "broken.png");
  EXPECT_EQ(std::string((std::istreambuf_iterator<char>(in)), {}), "the previous figure");
  for (const auto& e : fs::directory_iterator(out)) EXPECT_EQ(e.path().string().find(".tmp-"), std::string::npos);
}

TEST(Cli, InspectPrintsTheObjects) {
  const Outcome r = geofig("inspect " + std::string(GEOFIG_SOURCE_DIR) + "/scenes/dual-basis.yaml");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("\"beta_star\": {\"kind\": \"dual basis\", \"b1\": [1, -1, 1], \"b2\": [0, 1, -1], \"b3\": [0, 0, 1]"),
            std::string::npos)
      << r.out;
}

TEST(Cli, InspectPrintsNumbersThatReadBackToTheSameDouble) {
  const fs::path d = scratch("inspect-digits");
  std::ofstream(d / "r.yaml") << "let:\n  R: {rotation: {axis: ez, angle: 1}}\n  s: {vector: [0.1, 1e-300, 123456789.123]}\n"
                                 "draw: [{point: origin}]\n";
  const Outcome r = geofig("inspect " + (d / "r.yaml").string());
  ASSERT_EQ(r.status, 0) << r.err;
  char cos1[32];
  std::snprintf(cos1, sizeof cos1, "%.17g", std::cos(1.0));
  EXPECT_EQ(std::strtod(cos1, nullptr), std::strtod("0.5403023058681398", nullptr));
  EXPECT_NE(r.out.find("\"matrix\": [[0.5403023058681398, -0.8414709848078965, 0]"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\"value\": [0.1, 1e-300, 123456789.123]"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("inf"), std::string::npos);
  EXPECT_EQ(r.out.find("nan"), std::string::npos);
}

// A scene of the plane prints its values as the plane's: two coordinates, 2x2
// matrices, plane motions (R 2x2, o' in R^2), no trailing 0 or 1 of space.
TEST(Cli, InspectPrintsPlaneValuesIn2D) {
  const fs::path d = scratch("inspect-plane");
  std::ofstream(d / "plane.yaml") << "let:\n"
                                     "  F: {frame: {origin: [1, 2], basis: [[2, 0], [1, 1]]}}\n"
                                     "  c: {coordinates: {of: [4, 3], in: F}}\n"
                                     "  R: '[[0, -1], [1, 0]]'\n"
                                     "  m: {motion: 'motion(R, [1, 0])'}\n"
                                     "  y: 'm * [1, 1]'\n"
                                     "  s: {vector: 'transpose(R) * [0, 2]'}\n"
                                     "  t: 'rotation2d(0)'\n";
  const Outcome r = geofig("inspect " + (d / "plane.yaml").string());
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string expected[] = {
      "\"F\": {\"kind\": \"frame\", \"origin\": [1, 2], \"b1\": [2, 0], \"b2\": [1, 1], \"dimension\": 2, \"determinant\": 2}",
      "\"c\": {\"kind\": \"coordinates\", \"value\": [1, 1]}",  // eq. 3.15: [1, 2] + 1 [2, 0] + 1 [1, 1]
      "\"R\": {\"kind\": \"matrix\", \"value\": [[0, -1], [1, 0]]}",
      "\"m\": {\"kind\": \"motion\", \"R\": [[0, -1], [1, 0]], \"o_prime\": [1, 0], \"b1_prime\": [0, 1], \"b2_prime\": [-1, 0]}",
      "\"y\": {\"kind\": \"vector\", \"value\": [0, 1]}",  // eq. 4.7: R [1, 1] + o' = [-1, 1] + [1, 0]
      "\"s\": {\"kind\": \"vector\", \"value\": [2, 0]}",
      "\"t\": {\"kind\": \"matrix\", \"value\": [[1, 0], [0, 1]]}",  // -sin(0) prints as 0
  };
  for (const std::string& e : expected) EXPECT_NE(r.out.find(e), std::string::npos) << e << "\n" << r.out;
}

TEST(Cli, UsageErrorsAndHelp) {
  EXPECT_EQ(geofig("render --help").status, 0);
  EXPECT_EQ(geofig("inspect --help").status, 0);
  EXPECT_EQ(geofig("watch --help").status, 0);
  EXPECT_EQ(geofig("frobnicate").status, 1);
  EXPECT_EQ(geofig("render no/such/scene.yaml").status, 1);
  EXPECT_EQ(geofig("render --size 99999x10 x.yaml").status, 1);
}

TEST(Cli, UnwritableOutputIsAnEnvironmentFailure) {
  const Outcome r = geofig("render " + std::string(GEOFIG_SOURCE_DIR) + "/scenes/dual-basis.yaml -o /proc/nope");
  EXPECT_EQ(r.status, 2) << r.err;
}
}  // namespace

namespace {

using namespace geofig_cli_test;

const std::string kAnim = std::string(GEOFIG_SOURCE_DIR) + "/scenes/anim-euler-disc.yaml";

TEST(Animate, ShardsCoverEveryFrameOnce) {
  const fs::path dir = scratch("shards");
  for (int k = 0; k < 3; ++k) {
    const fs::path part = dir / std::to_string(k);
    ASSERT_EQ(geofig("animate " + kAnim + " -o " + part.string() + " --frames 0:11 --shard " + std::to_string(k) + "/3").status, 0);
  }
  std::vector<std::string> all;
  for (int k = 0; k < 3; ++k) {
    for (const auto& f : pngs(dir / std::to_string(k))) all.push_back(f);
  }
  std::sort(all.begin(), all.end());
  ASSERT_EQ(all.size(), 12u);  // 12 frames, each in exactly one shard
  EXPECT_TRUE(std::adjacent_find(all.begin(), all.end()) == all.end());
  EXPECT_EQ(all.front(), "anim-euler-disc-0000.png");
  EXPECT_EQ(all.back(), "anim-euler-disc-0011.png");
}

TEST(Animate, AFrameEqualsTheSceneRenderedWithItsParameter) {
  const fs::path dir = scratch("same-frame");
  const std::string w2 = std::string(GEOFIG_SOURCE_DIR) + "/bench/w2-rotation.yaml";
  ASSERT_EQ(geofig("animate " + w2 + " -o " + (dir / "anim").string() + " --frames 30:30").status, 0);
  // frame 30 of a 120-frame loop from 0 to 2 pi: theta = 2 pi 30 / 120
  const double theta = 0 + (2 * 3.14159265358979323846 - 0) * (30.0 / 120.0);
  char param[64];
  std::snprintf(param, sizeof param, "theta=%.17g", theta);
  ASSERT_EQ(geofig("render " + w2 + " --param " + param + " -o " + (dir / "render").string()).status, 0);
  // Same pixels; the frame's PNG also records the scene it came from.
  const std::string frame = bytes(dir / "anim" / "w2-rotation-0030.png");
  const std::string still = bytes(dir / "render" / "w2-rotation.png");
  ASSERT_FALSE(frame.empty());
  auto idat = [](const std::string& png) { return png.substr(png.find("IDAT")); };
  EXPECT_EQ(idat(frame), idat(still));
}

TEST(Animate, VideoThroughFfmpeg) {
  if (std::system("command -v ffmpeg >/dev/null 2>&1") != 0) GTEST_SKIP() << "ffmpeg is not installed";
  const fs::path dir = scratch("video");
  const Outcome r = geofig("animate " + kAnim + " -o " + dir.string() + " --frames 0:7 --video " + (dir / "a.mp4").string());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_GT(fs::file_size(dir / "a.mp4"), 1000u);
}

TEST(Animate, RefusesAStillSceneAndBadOptions) {
  EXPECT_EQ(geofig("animate " + std::string(GEOFIG_SOURCE_DIR) + "/scenes/dual-basis.yaml -o /tmp").status, 1);
  EXPECT_EQ(geofig("animate " + kAnim + " -o /tmp --shard 3/3").status, 1);
  EXPECT_EQ(geofig("animate " + kAnim + " -o /tmp --frames 5:2").status, 1);
}
}  // namespace

namespace {

using namespace geofig_cli_test;

const std::string kCheck = std::string(GEOFIG_SOURCE_DIR) + "/tests/check";

std::string json_of(const fs::path& report, const std::string& name) { return bytes(report / name / "report.json"); }

// A golden for tests/check/base.yaml, made the way a user makes one: check, look, accept.
fs::path base_golden(const std::string& test) {
  const fs::path g = scratch(test + "-golden"), r = scratch(test + "-golden-report");
  EXPECT_EQ(geofig("check " + kCheck + "/base.yaml --golden " + g.string() + " --report " + r.string()).status, 1);
  const Outcome a = geofig("accept base --golden " + g.string() + " --report " + r.string() + " --reason 'the test base'");
  EXPECT_EQ(a.status, 0) << a.err;
  EXPECT_EQ(geofig("check " + kCheck + "/base.yaml --golden " + g.string()).status, 0);
  return g;
}

// ctest renders scenes by their absolute paths; the golden's names, read by
// everyone who checks the repository out, name them as a user at its root would.
TEST(Accept, NamesScenesRelativeToWhereItRuns) {
  const fs::path g = scratch("relative-names-golden"), r = scratch("relative-names-report");
  EXPECT_EQ(geofig("check " + kCheck + "/base.yaml --golden " + g.string() + " --report " + r.string()).status, 1);
  EXPECT_NE(bytes(r / "base" / "names.txt").find(" at " + kCheck + "/base.yaml:"), std::string::npos);
  const std::string here = "cd " + std::string(GEOFIG_SOURCE_DIR) + " && env -u CI";
  ASSERT_EQ(geofig("accept base --golden " + g.string() + " --report " + r.string() + " --reason x", here).status, 0);
  const std::string names = bytes(g / "base.names.txt");
  EXPECT_NE(names.find("(point at tests/check/base.yaml:"), std::string::npos) << names;
  EXPECT_EQ(names.find(GEOFIG_SOURCE_DIR), std::string::npos) << names;
}

TEST(Check, CatchesAndAttributesAOnePixelMove) {
  const fs::path g = base_golden("moved"), r = scratch("r-moved");
  const Outcome o = geofig("check " + kCheck + "/moved/base.yaml --golden " + g.string() + " --report " + r.string());
  EXPECT_EQ(o.status, 1);
  const std::string j = json_of(r, "base");
  EXPECT_NE(j.find("\"name\": \"point #1 (point at"), std::string::npos) << j;
  EXPECT_NE(j.find("\"verdict\": \"moved\""), std::string::npos) << j;
  EXPECT_NE(j.find("\"real\": 0,"), std::string::npos) << "a one-pixel move is no real difference, yet it fails: " << j;
}

TEST(Check, CatchesAndAttributesAChangedLabel) {
  const fs::path g = base_golden("label"), r = scratch("r-label");
  EXPECT_EQ(geofig("check " + kCheck + "/label/base.yaml --golden " + g.string() + " --report " + r.string()).status, 1);
  const std::string j = json_of(r, "base");
  EXPECT_NE(j.find("\"name\": \"label \\\\vec{b}_2\", \"verdict\": \"missing\""), std::string::npos) << j;
  EXPECT_NE(j.find("\"name\": \"label \\\\vec{b}_3\", \"verdict\": \"new\""), std::string::npos) << j;
}

TEST(Check, CatchesAndAttributesARemovedThinLine) {
  const fs::path g = base_golden("removed"), r = scratch("r-removed");
  EXPECT_EQ(geofig("check " + kCheck + "/removed/base.yaml --golden " + g.string() + " --report " + r.string()).status, 1);
  const std::string j = json_of(r, "base");
  EXPECT_NE(j.find("\"name\": \"segment #1 (segment at"), std::string::npos) << j;
  EXPECT_NE(j.find("\"verdict\": \"missing\""), std::string::npos) << j;
  // The line is a small part of the image; the check fails on the object, not on a global budget.
  EXPECT_NE(j.find("\"pixels\": 120000"), std::string::npos);
}

TEST(Check, TwoScenesRenderIdentically) {
  EXPECT_EQ(geofig("check " + kCheck + "/base.yaml --against " + kCheck + "/base.yaml").status, 0);
  EXPECT_EQ(geofig("check " + kCheck + "/moved/base.yaml --against " + kCheck + "/base.yaml --report " +
                   scratch("r-against").string()).status, 1);
}

TEST(Check, MissingGoldenFailsAndWritesTheCandidate) {
  const fs::path r = scratch("r-missing");
  EXPECT_EQ(geofig("check " + kCheck + "/base.yaml --golden " + scratch("none").string() + " --report " + r.string()).status, 1);
  EXPECT_TRUE(fs::exists(r / "base" / "actual.png"));
  EXPECT_TRUE(fs::exists(r / "index.html"));
}

TEST(Check, CiNeverAccepts) {
  const fs::path r = scratch("r-ci"), g = scratch("ci-golden");
  geofig("check " + kCheck + "/base.yaml --golden " + g.string() + " --report " + r.string());
  const std::string accept = "accept base --golden " + g.string() + " --report " + r.string() + " --reason x";
  for (const char* ci : {"CI=true", "CI=1"}) {
    const Outcome o = geofig(accept, std::string("env ") + ci);
    EXPECT_EQ(o.status, 1) << ci;
    EXPECT_NE(o.err.find("CI never accepts a golden"), std::string::npos) << o.err;
    EXPECT_FALSE(fs::exists(g / "base.png")) << "a refused accept wrote the golden";
  }
  EXPECT_EQ(geofig("accept base --golden " + g.string() + " --report " + r.string()).status, 1) << "a reason is required";
  EXPECT_FALSE(fs::exists(g / "base.png"));
  // The same accept at a workstation (CI unset, or CI=false) does write it.
  EXPECT_EQ(geofig(accept, "env CI=false").status, 0);
  EXPECT_TRUE(fs::exists(g / "base.png"));
}

// The report page in a real headless browser: every failure is on it, and its views work.
TEST(Check, ReportPageInHeadlessChromium) {
  if (std::system("command -v chromium >/dev/null 2>&1") != 0) GTEST_SKIP() << "chromium is not installed";
  const fs::path g = base_golden("browser"), r = scratch("r-browser");
  geofig("check " + kCheck + "/moved/base.yaml " + kCheck + "/base.yaml --golden " + g.string() + " --report " + r.string());
  const fs::path profile = scratch("chromium-profile");
  auto dom = [&](const std::string& hash) {
    const fs::path out = r / "dom.html";
    const std::string cmd = "timeout 60 chromium --headless --no-sandbox --disable-gpu --disable-quic --no-first-run "
                            "--disable-background-networking --disable-component-update --disable-sync --user-data-dir=" +
                            profile.string() + " --virtual-time-budget=2000 --dump-dom 'file://" + (r / "index.html").string() +
                            hash + "' > " + out.string() + " 2>/dev/null";
    EXPECT_EQ(std::system(cmd.c_str()), 0);
    return bytes(out);
  };
  const std::string page = dom("");
  EXPECT_NE(page.find("1 of 2 failed"), std::string::npos) << page.substr(0, 400);
  EXPECT_NE(page.find("<section class=\"failure\" id=\"base\""), std::string::npos);
  EXPECT_NE(page.find("moved (12 of"), std::string::npos);
  EXPECT_NE(page.find("geofig accept base --golden"), std::string::npos);
  EXPECT_NE(page.find("data-view=\"side\""), std::string::npos) << "the side-by-side view opens first";
  for (const char* view : {"diff", "classes", "flicker"}) {
    const std::string p = dom(std::string("#base/") + view);
    EXPECT_NE(p.find(std::string("class=\"view ") + view + " active\""), std::string::npos) << view;
  }
}
}  // namespace

namespace {

using namespace geofig_cli_test;

// One parser for every command (src/cli/options.h): the conventions of git,
// ripgrep and clang.
TEST(Conventions, EveryCommandTakesHelpAndExitsZero) {
  for (const char* c : {"render", "inspect", "watch", "animate", "check", "accept", "report", "sheet", "serve"}) {
    for (const char* h : {"--help", "-h"}) {
      const Outcome o = geofig(std::string(c) + " " + h);
      EXPECT_EQ(o.status, 0) << c << " " << h << ": " << o.err;
      EXPECT_EQ(o.out.rfind("usage: geofig " + std::string(c), 0), 0u) << c << ": " << o.out;
    }
  }
  EXPECT_EQ(geofig("--help").status, 0);
}

TEST(Conventions, ValuesWithEqualsOrApart) {
  const fs::path a = scratch("equals-a"), b = scratch("equals-b");
  const std::string scene = std::string(GEOFIG_SOURCE_DIR) + "/scenes/dual-basis.yaml";
  ASSERT_EQ(geofig("render " + scene + " --output=" + a.string() + " --dpi=150 --size=400x300").status, 0);
  ASSERT_EQ(geofig("render " + scene + " -o " + b.string() + " --dpi 150 --size 400x300").status, 0);
  EXPECT_EQ(bytes(a / "dual-basis.png"), bytes(b / "dual-basis.png"));
}

TEST(Conventions, MisspeltCommandsAndOptionsGetADidYouMean) {
  const Outcome cmd = geofig("rendr x.yaml");
  EXPECT_EQ(cmd.status, 1);
  EXPECT_NE(cmd.err.find("geofig: error: unknown command 'rendr'; did you mean 'render'?"), std::string::npos) << cmd.err;
  const Outcome opt = geofig("render --sise 10x10 x.yaml");
  EXPECT_EQ(opt.status, 1);
  EXPECT_NE(opt.err.find("geofig render: error: unknown option '--sise'; did you mean '--size'?"), std::string::npos) << opt.err;
  const Outcome anim = geofig("animate x.yaml --frmes 0:3");
  EXPECT_NE(anim.err.find("geofig animate: error: unknown option '--frmes'; did you mean '--frames'?"), std::string::npos)
      << anim.err;
  const Outcome flag = geofig("sheet --labels=yes");
  EXPECT_NE(flag.err.find("geofig sheet: error: --labels takes no value"), std::string::npos) << flag.err;
  const Outcome missing = geofig("render x.yaml --dpi");
  EXPECT_NE(missing.err.find("geofig render: error: --dpi needs a value (N)"), std::string::npos) << missing.err;
}


TEST(Conventions, OutputFileForOneScene) {
  const fs::path d = scratch("output-file");
  const std::string scene = std::string(GEOFIG_SOURCE_DIR) + "/scenes/dual-basis.yaml";
  const Outcome one = geofig("render " + scene + " -o " + (d / "sub" / "fig.png").string());
  EXPECT_EQ(one.status, 0) << one.err;
  EXPECT_TRUE(fs::is_regular_file(d / "sub" / "fig.png")) << "a file, not a directory fig.png/";
  const Outcome two = geofig("render " + scene + " " + kAnim + " -o " + (d / "two.png").string());
  EXPECT_EQ(two.status, 1);
  EXPECT_NE(two.err.find("geofig render: error: -o " + (d / "two.png").string() + " names one file, but 2 scenes"),
            std::string::npos) << two.err;
  EXPECT_FALSE(fs::exists(d / "two.png"));
}

TEST(Conventions, AParamTheSceneDoesNotHaveIsAnError) {
  const fs::path d = scratch("unknown-param");
  const Outcome r = geofig("render " + kAnim + " --param thetta=1 -o " + d.string());
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find(kAnim + ": error: --param 'thetta': the scene has no parameter of that name; did you mean 'theta'?"),
            std::string::npos) << r.err;
  EXPECT_TRUE(pngs(d).empty());
  EXPECT_EQ(geofig("render " + kAnim + " --param theta=1 -o " + d.string()).status, 0);
}

TEST(Conventions, SceneFromStandardInput) {
  const fs::path d = scratch("stdin");
  const std::string scene = std::string(GEOFIG_SOURCE_DIR) + "/scenes/dual-basis.yaml";
  const Outcome r = geofig("render - -o " + (d / "piped.png").string() + " < " + scene);
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out, "<stdin> -> " + (d / "piped.png").string() + "\n");
  ASSERT_EQ(geofig("render " + scene + " -o " + d.string()).status, 0);
  EXPECT_EQ(bytes(d / "piped.png"), bytes(d / "dual-basis.png")) << "the same figure as from the file";
  const fs::path bad = d / "bad.yaml";
  std::ofstream(bad) << "draw:\n  - vector: [1, 2,, 3]\n";
  const Outcome e = geofig("render - -o " + d.string() + " < " + bad.string());
  EXPECT_EQ(e.status, 1);
  EXPECT_EQ(e.err.rfind("<stdin>:2:", 0), 0u) << e.err;
}

TEST(Output, SizesInPhysicalUnits) {
  const fs::path d = scratch("units");
  const fs::path scene = d / "units.yaml";
  std::ofstream(scene) << "figure: {size: [\"2 in\", \"72 pt\"], dpi: 100}\ndraw:\n  - vector: [1, 0, 0]\n";
  ASSERT_EQ(geofig("render " + scene.string() + " -o " + d.string()).status, 0);
  const std::string png = bytes(d / "units.png");
  ASSERT_GT(png.size(), 24u);
  auto be32 = [&](size_t at) {
    return (uint32_t(uint8_t(png[at])) << 24) | (uint32_t(uint8_t(png[at + 1])) << 16) |
           (uint32_t(uint8_t(png[at + 2])) << 8) | uint32_t(uint8_t(png[at + 3]));
  };
  EXPECT_EQ(be32(16), 200u) << "2 in at 100 dpi";
  EXPECT_EQ(be32(20), 100u) << "72 pt is an inch";
  std::ofstream(scene) << "figure: {size: [\"2 furlongs\", 100]}\ndraw:\n  - vector: [1, 0, 0]\n";
  const Outcome bad = geofig("render " + scene.string() + " -o " + d.string());
  EXPECT_EQ(bad.status, 1);
  EXPECT_NE(bad.err.find(":1:17: error: unknown unit 'furlongs': a length is a number of pixels or a number with cm, mm, in, pt or px"),
            std::string::npos)
      << bad.err;
}

TEST(Output, VectorFormats) {
  const fs::path d = scratch("vector");
  const std::string dual = std::string(GEOFIG_SOURCE_DIR) + "/scenes/dual-basis.yaml";
  // --format, a comma list: one file per format, named for it.
  const Outcome both = geofig("render " + dual + " --format pdf,svg -o " + d.string());
  ASSERT_EQ(both.status, 0) << both.err;
  EXPECT_EQ(bytes(d / "dual-basis.pdf").substr(0, 5), "%PDF-");
  EXPECT_NE(bytes(d / "dual-basis.svg").find("<svg"), std::string::npos);
  EXPECT_FALSE(fs::exists(d / "dual-basis.png"));
  // -o FILE.pdf: that file, in that format.
  ASSERT_EQ(geofig("render " + dual + " -o " + (d / "mine.PDF").string()).status, 0);
  EXPECT_EQ(bytes(d / "mine.PDF").substr(0, 5), "%PDF-");
  // Refusals: another format than the file's, an unknown one.
  const Outcome clash = geofig("render " + dual + " --format svg -o " + (d / "x.pdf").string());
  EXPECT_EQ(clash.status, 1);
  EXPECT_NE(clash.err.find("names a pdf file, but --format asks for another"), std::string::npos) << clash.err;
  const Outcome eps = geofig("render " + dual + " --format eps -o " + d.string());
  EXPECT_EQ(eps.status, 1);
  EXPECT_NE(eps.err.find("unknown format 'eps' (png, pdf, svg or pdf_tex)"), std::string::npos) << eps.err;
  // A scene's own formats; a bad one at its line and column, nothing written.
  const fs::path scene = d / "both.yaml";
  std::ofstream(scene) << "figure: {size: [200, 100], formats: [pdf, png]}\ndraw:\n  - vector: [1, 0, 0]\n";
  ASSERT_EQ(geofig("render " + scene.string() + " -o " + d.string()).status, 0);
  EXPECT_TRUE(fs::exists(d / "both.pdf"));
  EXPECT_TRUE(fs::exists(d / "both.png"));
  std::ofstream(d / "bad.yaml") << "figure: {formats: [pdf, tiff]}\ndraw:\n  - vector: [1, 0, 0]\n";
  const Outcome bad = geofig("render " + (d / "bad.yaml").string() + " -o " + d.string());
  EXPECT_EQ(bad.status, 1);
  EXPECT_NE(bad.err.find("bad.yaml:1:25: error: unknown format 'tiff' (png, pdf, svg or pdf_tex)"), std::string::npos) << bad.err;
  EXPECT_FALSE(fs::exists(d / "bad.pdf"));
  std::ofstream(d / "twice.yaml") << "figure: {formats: [pdf, PDF]}\ndraw:\n  - vector: [1, 0, 0]\n";
  EXPECT_NE(geofig("render " + (d / "twice.yaml").string() + " -o " + d.string()).err.find("format PDF is listed twice"),
            std::string::npos);
}

TEST(Check, AVectorFormatIsJudgedAgainstThePngGolden) {
  const fs::path d = scratch("check-vector");
  const std::string scene = std::string(GEOFIG_SOURCE_DIR) + "/scenes/fig-6-1-axis-of-motion.yaml";
  const std::string golden = std::string(GEOFIG_SOURCE_DIR) + "/tests/golden";
  const Outcome ok = geofig("check " + scene + " --golden " + golden + " --report " + (d / "r").string() + " --format pdf");
  EXPECT_EQ(ok.status, 0) << ok.out << ok.err;
  EXPECT_NE(ok.out.find("PASS fig-6-1-axis-of-motion (exact)"), std::string::npos) << ok.out;
  EXPECT_NE(ok.out.find("PASS fig-6-1-axis-of-motion.pdf (within the vector tier"), std::string::npos) << ok.out;
  // Against the golden of an edit (a body moved along the axis) the vector
  // figure fails too, naming its objects, and is a candidate to accept, as the PNG is.
  fs::create_directories(d / "g");
  {
    std::string text = bytes(scene);
    const std::string from = "k1: {point: 'a.P + [1.2, 0, -0.1]'}";
    ASSERT_NE(text.find(from), std::string::npos);
    text.replace(text.find(from), from.size(), "k1: {point: 'a.P + [1.2, 0, 0.3]'}");
    std::ofstream(d / "fig-6-1-axis-of-motion.yaml") << text;
  }
  ASSERT_EQ(geofig("render " + (d / "fig-6-1-axis-of-motion.yaml").string() + " -o " +
                   (d / "g" / "fig-6-1-axis-of-motion.png").string()).status, 0);
  const Outcome bad = geofig("check " + scene + " --golden " + (d / "g").string() + " --report " + (d / "r").string() +
                             " --format pdf");
  EXPECT_EQ(bad.status, 1);
  EXPECT_NE(bad.out.find("FAIL fig-6-1-axis-of-motion.pdf"), std::string::npos) << bad.out;
  EXPECT_NE(bad.out.find("geofig accept fig-6-1-axis-of-motion fig-6-1-axis-of-motion.pdf --golden"), std::string::npos) << bad.out;
  const std::string json = bytes(d / "r" / "fig-6-1-axis-of-motion.pdf" / "report.json");
  EXPECT_NE(json.find("\"vector\": true"), std::string::npos) << json;
  EXPECT_NE(json.find("\"verdict\": \"changed\""), std::string::npos) << json;
  // Accepting the PDF approves its raster's digest in the PNG's manifest and
  // leaves the PNG golden as it was: the next check passes the PDF exactly.
  const std::string png_before = bytes(d / "g" / "fig-6-1-axis-of-motion.png");
  const Outcome accepted = geofig("accept fig-6-1-axis-of-motion.pdf --golden " + (d / "g").string() + " --report " +
                                  (d / "r").string() + " --reason 'looked at'");
  ASSERT_EQ(accepted.status, 0) << accepted.out << accepted.err;
  EXPECT_EQ(bytes(d / "g" / "fig-6-1-axis-of-motion.png"), png_before);
  EXPECT_NE(bytes(d / "g" / "fig-6-1-axis-of-motion.digests").find("pdf rasterized by pdftocairo, "), std::string::npos);
  const Outcome again = geofig("check " + scene + " --golden " + (d / "g").string() + " --report " + (d / "r").string() +
                               " --format pdf");
  EXPECT_EQ(again.status, 1);  // the PNG still differs
  EXPECT_NE(again.out.find("FAIL fig-6-1-axis-of-motion: "), std::string::npos) << again.out;
  EXPECT_NE(again.out.find("PASS fig-6-1-axis-of-motion.pdf (exact"), std::string::npos) << again.out;
}

TEST(Report, OnePageLinksTheReportOfEveryFailedCheck) {
  // As a ctest run of geofig_add_golden_tests leaves them: one report folder per test.
  const fs::path d = scratch("report-summary");
  const std::string golden = std::string(GEOFIG_SOURCE_DIR) + "/tests/golden";
  for (const char* name : {"fig-3-2-scalars", "fig-3-5-coordinates"}) {
    // Each checked against the other's golden: both fail.
    fs::create_directories(d / "g");
    const std::string other = std::string(name) == "fig-3-2-scalars" ? "fig-3-5-coordinates" : "fig-3-2-scalars";
    fs::copy_file(golden + "/" + other + ".png", d / "g" / (std::string(name) + ".png"), fs::copy_options::overwrite_existing);
    const Outcome r = geofig("check " + std::string(GEOFIG_SOURCE_DIR) + "/scenes/" + name + ".yaml --golden " +
                             (d / "g").string() + " --report " + (d / "r" / name).string());
    EXPECT_EQ(r.status, 1) << r.out;
  }
  const Outcome summary = geofig("report " + (d / "r").string());
  ASSERT_EQ(summary.status, 0) << summary.err;
  EXPECT_NE(summary.out.find("(2 checks failed)"), std::string::npos) << summary.out;
  const std::string page = bytes(d / "r" / "index.html");
  EXPECT_NE(page.find("href=\"fig-3-2-scalars/index.html#fig-3-2-scalars\""), std::string::npos) << page;
  EXPECT_NE(page.find("href=\"fig-3-5-coordinates/index.html#fig-3-5-coordinates\""), std::string::npos) << page;
  // A check's own report folder is no run of many: refused, its page kept.
  const std::string own = bytes(d / "r" / "fig-3-2-scalars" / "index.html");
  const Outcome refused = geofig("report " + (d / "r" / "fig-3-2-scalars").string());
  EXPECT_EQ(refused.status, 1);
  EXPECT_NE(refused.err.find("is the page of one check"), std::string::npos) << refused.err;
  EXPECT_EQ(bytes(d / "r" / "fig-3-2-scalars" / "index.html"), own);
  // Every check passing again: the stale summary goes.
  fs::remove_all(d / "r" / "fig-3-2-scalars");
  fs::remove_all(d / "r" / "fig-3-5-coordinates");
  const Outcome none = geofig("report " + (d / "r").string());
  EXPECT_EQ(none.status, 0);
  EXPECT_FALSE(fs::exists(d / "r" / "index.html"));
}

TEST(Check, AUsersOwnFigurePassesInEveryFormatWithoutOverrides) {
  // An axis of motion (a dashed arc on a translucent plane) and a helix with
  // a head: its golden made by `render`, its PDF and SVG must pass against it.
  const fs::path d = scratch("check-own-vector");
  std::ofstream(d / "screw.yaml") << "figure: {size: [1200, 1000], dpi: 300}\n"
                                     "camera: {elevation: 20, azimuth: -35, fit: content, fov: 30}\n"
                                     "let:\n"
                                     "  m: {motion: {rotation: {axis: [0, 0, 1], angle: 70 deg}, translation: [1.2, 0.3, 1.0]}}\n"
                                     "  a: {axis_of_motion: m}\n"
                                     "draw:\n"
                                     "  - axis_of_motion: a\n"
                                     "  - curve: {point: '[cos(t), sin(t), t/8]', over: {t: [0, 4*pi]}, samples: 200}\n"
                                     "    arrow: true\n"
                                     "    color: orange\n";
  fs::create_directories(d / "g");
  ASSERT_EQ(geofig("render " + (d / "screw.yaml").string() + " -o " + (d / "g" / "screw.png").string()).status, 0);
  const Outcome r = geofig("check " + (d / "screw.yaml").string() + " --golden " + (d / "g").string() + " --report " +
                           (d / "r").string() + " --format pdf,svg");
  EXPECT_EQ(r.status, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("PASS screw.pdf (within the vector tier"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("PASS screw.svg (within the vector tier"), std::string::npos) << r.out;
}

TEST(Output, FlatSurfacesAreVectorFillsWhereTheyLookTheSame) {
  const fs::path d = scratch("vector-surfaces");
  // Two translucent flat planes: apart on screen, each is a fill (no image in
  // the PDF); crossing, they stay images unless the scene forces fills.
  const auto scene = [&](const std::string& name, const std::string& surfaces, double shift) {
    std::ofstream(d / (name + ".yaml"))
        << "figure: {size: [400, 300], dpi: 100" << surfaces << "}\n"
        << "camera: {target: [0, 0, 0], elevation: 25, azimuth: -60, distance: 9}\n"
        << "draw:\n"
        << "  - plane: {span: [[1, 0, 0], [0, 1, 0]]}\n    opacity: 0.4\n"
        << "  - plane: {span: [[1, 0, 0], [0, 0, 1]]}\n    at: [" << shift << ", 0, 0]\n    opacity: 0.4\n    color: orange\n"
        << "  - vector: [0.5, 0.5, 1]\n";
    const Outcome r = geofig("render " + (d / (name + ".yaml")).string() + " --format pdf -o " + d.string());
    EXPECT_EQ(r.status, 0) << r.err;
    return bytes(d / (name + ".pdf")).find("/Subtype /Image") != std::string::npos;
  };
  EXPECT_FALSE(scene("apart", "", -3.5)) << "planes apart on screen are fills";
  EXPECT_TRUE(scene("crossing", "", 0)) << "crossing planes are images";
  EXPECT_FALSE(scene("forced", ", surfaces: vector", 0)) << "surfaces: vector makes them fills";
  EXPECT_TRUE(scene("images", ", surfaces: image", -3.5)) << "surfaces: image keeps them images";
  std::ofstream(d / "bad.yaml") << "figure: {surfaces: mesh}\ndraw:\n  - vector: [1, 0, 0]\n";
  const Outcome bad = geofig("render " + (d / "bad.yaml").string() + " -o " + d.string());
  EXPECT_NE(bad.err.find("bad.yaml:1:20: error: surfaces is auto, image or vector"), std::string::npos) << bad.err;
}

// geofig lint on d/NAME.yaml: the figure and camera lines `head`, then the items.
Outcome lint_scene(const fs::path& d, const std::string& name, const std::string& head, const std::string& draw) {
  std::ofstream(d / (name + ".yaml")) << head << "draw:\n" << draw;
  return geofig("lint " + (d / (name + ".yaml")).string());
}

TEST(Lint, EachWarningFiresOnASceneMadeToTriggerIt) {
  const fs::path d = scratch("lint");
  const auto lint = [&](const std::string& name, const std::string& draw) {
    return lint_scene(d, name, "figure: {size: [400, 300], dpi: 100}\ncamera: {projection: orthographic, target: [0, 0], height: 3}\n", draw);
  };
  const Outcome clean = lint("clean", "  - segment: [[-1, 0, 0], [1, 0, 0]]\n    label: {text: 'x', placement: above}\n");
  EXPECT_EQ(clean.status, 0) << clean.out << clean.err;
  EXPECT_EQ(clean.out, "");
  const Outcome on = lint("on", "  - segment: [[-1, 0, 0], [1, 0, 0]]\n  - label: 'xyz'\n    at: [0, 0, 0]\n    placement: center\n");
  EXPECT_EQ(on.status, 1);
  EXPECT_NE(on.out.find("on.yaml:5:12: warning: label 'xyz' lies on segment at "), std::string::npos) << on.out;
  // Centred labels stay where they are put (others are placed off each other).
  const Outcome two = lint("two", "  - label: 'abc'\n    at: [0, 0, 0]\n    placement: center\n  - label: 'abd'\n    at: [0, 0, 0]\n    placement: center\n");
  EXPECT_NE(two.out.find("two.yaml:7:12: warning: label 'abd' overprints label 'abc'"), std::string::npos) << two.out;
  const Outcome clipped = lint("clipped", "  - label: 'far'\n    at: [1.95, 0, 0]\n    placement: center\n");
  EXPECT_NE(clipped.out.find("clipped.yaml:4:12: warning: label 'far' is clipped at the edge of its panel"), std::string::npos)
      << clipped.out;
  const Outcome cut = lint("cut", "  - vector: [3, 0, 0]\n");
  EXPECT_NE(cut.out.find("cut.yaml:4:5: warning: vector at "), std::string::npos) << cut.out;
  EXPECT_NE(cut.out.find("is cut at the edge of its panel"), std::string::npos) << cut.out;
  const Outcome same = lint("same", "  - segment: [[-1, 0, 0], [1, 0, 0]]\n  - segment: [[-0.5, 0, 0], [0.5, 0, 0]]\n");
  EXPECT_NE(same.out.find("same.yaml:5:5: warning: segment at "), std::string::npos) << same.out;
  EXPECT_NE(same.out.find("is drawn on top of segment at "), std::string::npos) << same.out;
  const Outcome arc = lint("arc", "  - arc: {center: [0, 0, 0], axis: [0, 0, 1], from: [1, 0, 0], angle: 0.0001, radius: 0.5}\n");
  EXPECT_NE(arc.out.find("arc.yaml:4:5: warning: arc at "), std::string::npos) << arc.out;
  EXPECT_NE(arc.out.find("is an arc of no length on the figure"), std::string::npos) << arc.out;
  // No internal counter names an item: "segment #1" matches nothing the scene says.
  EXPECT_EQ(same.out.find(" #"), std::string::npos) << same.out;
  // An animation is looked at in every frame: a label crossing a wall in frame 5 only.
  std::ofstream(d / "anim.yaml") << "figure: {size: [400, 300], dpi: 100}\n"
                                 << "camera: {projection: orthographic, target: [0, 0, 0], height: 4, elevation: 90, azimuth: -90}\n"
                                 << "animate: {frames: 11, params: {t: {from: -1.5, to: 1.5}}}\n"
                                 << "draw:\n  - segment: [[0, -2, 0], [0, 2, 0]]\n    name: wall\n"
                                 << "  - label: 'W'\n    at: '[t, 0, 0]'\n    placement: center\n";
  const Outcome anim = geofig("lint " + (d / "anim.yaml").string());
  EXPECT_EQ(anim.status, 1);
  EXPECT_NE(anim.out.find("anim.yaml:7:12: warning: label 'W' lies on wall (segment at "), std::string::npos) << anim.out;
  EXPECT_NE(anim.out.find(") (frame 5)\n"), std::string::npos) << anim.out;
  const Outcome sampled = geofig("lint --frames 0:2 " + (d / "anim.yaml").string());
  EXPECT_EQ(sampled.status, 0) << sampled.out;  // frames 0 to 2 only: the label is left of the wall
  // A label within another's halo, their glyphs apart: the halo erases part of it.
  std::ofstream(d / "halo.yaml") << "figure: {size: [400, 300], dpi: 100}\n"
                                 << "camera: {projection: orthographic, target: [0, 0, 0], height: 3, elevation: 90, azimuth: -90}\n"
                                 << "draw:\n  - label: 'a'\n    at: [0, 0, 0]\n    placement: center\n"
                                 << "  - label: 'b'\n    at: [0.04, 0, 0]\n    placement: center\n";
  const Outcome halo = geofig("lint " + (d / "halo.yaml").string());
  EXPECT_NE(halo.out.find("halo.yaml:7:12: warning: label 'b' lies in the halo of label 'a', which erases part of it"),
            std::string::npos)
      << halo.out;
  // Lint writes nothing, and bad input is an error as everywhere.
  EXPECT_FALSE(fs::exists(d / "on.png"));
  EXPECT_FALSE(fs::exists("figures/on.png"));
  std::ofstream(d / "bad.yaml") << "draw:\n  - vector: [1, 0, nope]\n";
  const Outcome bad = geofig("lint " + (d / "bad.yaml").string());
  EXPECT_EQ(bad.status, 1);
  EXPECT_NE(bad.err.find("bad.yaml:2:"), std::string::npos) << bad.err;
  EXPECT_NE(bad.err.find(": error:"), std::string::npos) << bad.err;
}

// A label's halo (the paper painted round its glyphs, after every stroke)
// over another item's line cuts a gap in it: a finding; the same label moved
// off, or over its own item's ink, none.
TEST(Lint, AHaloHidingAnotherItemsInkIsAFinding) {
  const fs::path d = scratch("lint-halo");
  const std::string head = "figure: {size: [400, 300], dpi: 200}\n"
                           "camera: {projection: orthographic, target: [0, 0, 0], height: 3, elevation: 90, azimuth: -90}\n";
  const auto lint = [&](const std::string& name, const std::string& draw) {
    return lint_scene(d, name, head, "  - segment: [[-1, 0, 0], [1, 0, 0]]\n    name: rod\n" + draw);
  };
  // The M's feet 3 px above the rod's ink: no glyph on it, the halo (4 px at 200 dpi) cuts into it.
  const Outcome over = lint("over", "  - label: 'M'\n    at: [0, 0.145, 0]\n    placement: center\n");
  EXPECT_EQ(over.status, 1);
  EXPECT_NE(over.out.find("over.yaml:6:12: warning: the halo of label 'M' hides part of rod (segment at "), std::string::npos)
      << over.out;
  EXPECT_EQ(over.out.find("lies on"), std::string::npos) << over.out;
  const Outcome off = lint("off", "  - label: 'M'\n    at: [0, 0.5, 0]\n    placement: center\n");
  EXPECT_EQ(off.status, 0) << off.out;
  // Grazing: the halo thins the rod's edge by a pixel row but cuts no gap.
  const Outcome grazing = lint("grazing", "  - label: 'M'\n    at: [0, 0.175, 0]\n    placement: center\n");
  EXPECT_EQ(grazing.status, 0) << grazing.out;
  // A segment's own label in the same place hides only its own ink.
  const Outcome own = lint_scene(d, "own", head, "  - segment: [[-1, 0, 0], [1, 0, 0]]\n    label: {text: 'M', placement: center}\n");
  EXPECT_EQ(own.out.find("warning: the halo of"), std::string::npos) << own.out;
}

// Placement knows the rule lint reports by: a label whose preferred side
// below its anchor sets it where the centred 'M' above hides the rod (its
// feet 3 px above the rod's ink) takes another side, and lints clean.
TEST(Lint, PlacementMovesALabelWhoseHaloWouldCutAnotherItemsLine) {
  const fs::path d = scratch("lint-halo-placed");
  const std::string head = "figure: {size: [400, 300], dpi: 200}\n"
                           "camera: {projection: orthographic, target: [0, 0, 0], height: 3, elevation: 90, azimuth: -90}\n";
  const std::string rod = "  - segment: [[-1, 0, 0], [1, 0, 0]]\n    name: rod\n";
  // 'M' below an anchor at 0.33 is set where the centred one at 0.145 is (its glyphs 0.28 tall below the anchor).
  const Outcome there = lint_scene(d, "there", head, rod + "  - label: 'M'\n    at: [0, 0.145, 0]\n    placement: center\n");
  EXPECT_NE(there.out.find("warning: the halo of label 'M' hides part of rod"), std::string::npos) << there.out;
  const Outcome placed = lint_scene(d, "placed", head, rod + "  - label: 'M'\n    at: [0, 0.33, 0]\n    placement: below\n");
  EXPECT_EQ(placed.status, 0) << placed.out;
}

// Faces that meet along an edge draw it twice, and it reads as one edge:
// not "drawn on top". Two patches in one plane covering each other are.
TEST(Lint, FacesSharingOnlyAnEdgeAreNotDrawnOnTop) {
  const fs::path d = scratch("lint-faces");
  const auto lint = [&](const std::string& name, const std::string& draw) {
    return lint_scene(d, name, "figure: {size: [400, 300], dpi: 100}\n"
                      "camera: {projection: orthographic, target: [0.5, 0.5, 0.5], height: 3, elevation: 25, azimuth: -60}\n", draw);
  };
  const Outcome box = lint("box", "  - box: {span: [[1, 0, 0], [0, 1, 0], [0, 0, 1]]}\n");
  EXPECT_EQ(box.status, 0) << box.out;
  // Two planes meeting at a right angle along the x axis, folded (both on one side of it on screen).
  const Outcome fold = lint("fold", "  - plane: {span: [[1, 0, 0], [0, 1, 0]]}\n  - plane: {span: [[1, 0, 0], [0, 0, 1]]}\n");
  EXPECT_EQ(fold.status, 0) << fold.out;
  // Side by side in one plane, on either side of their common side.
  const Outcome side = lint("side", "  - plane: {span: [[1, 0, 0], [0, 1, 0]]}\n  - plane: {span: [[1, 0, 0], [0, 1, 0]]}\n    at: [1, 0, 0]\n");
  EXPECT_EQ(side.status, 0) << side.out;
  // One patch over part of the other, a side in common: drawn on top, as before.
  const Outcome nested = lint("nested", "  - plane: {span: [[1, 0, 0], [0, 1, 0]]}\n  - plane: {span: [[1, 0, 0], [0, 0.5, 0]]}\n");
  EXPECT_NE(nested.out.find("nested.yaml:5:5: warning: plane at "), std::string::npos) << nested.out;
  EXPECT_NE(nested.out.find("is drawn on top of plane at "), std::string::npos) << nested.out;
  const Outcome sides = lint("sides", "  - parallelogram: {span: [[1, 0, 0], [0, 1, 0]]}\n  - parallelogram: {span: [[0.5, 0, 0], [0, 1, 0]]}\n");
  EXPECT_NE(sides.out.find("is drawn on top of parallelogram at "), std::string::npos) << sides.out;
  // Two translucent planes overlapping with no side along another's: not reported, as before.
  const Outcome apart = lint("apart", "  - plane: {span: [[1, 0, 0], [0, 1, 0]]}\n    opacity: 0.3\n"
                                      "  - plane: {span: [[1, 0, 0], [0, 1, 0]]}\n    at: [0.3, 0.3, 0]\n    opacity: 0.3\n");
  EXPECT_EQ(apart.status, 0) << apart.out;
  // Two opaque boxes sharing a face: the shared wall lies inside them, its
  // edges are where they meet. Two glass boxes so show the wall twice, darker,
  // and its edges in both boxes' looks: drawn on top, as the reader sees it.
  const std::string two = "  - box: {span: [[1, 0, 0], [0, 1, 0], [0, 0, 1]]}\n    opacity: OP\n"
                          "  - box: {origin: [1, 0, 0], span: [[1, 0, 0], [0, 1, 0], [0, 0, 1]]}\n    opacity: OP\n";
  const auto boxes = [&](const std::string& name, const std::string& opacity) {
    std::string draw = two;
    for (size_t at; (at = draw.find("OP")) != std::string::npos;) draw.replace(at, 2, opacity);
    return lint(name, draw);
  };
  const Outcome solids = boxes("solids", "1");
  EXPECT_EQ(solids.status, 0) << solids.out;
  const Outcome glass = boxes("glass", "0.3");
  EXPECT_NE(glass.out.find("is drawn on top of box at "), std::string::npos) << glass.out;
}

// Lint sees what the reader sees: an opaque box's edge behind it, drawn
// `hidden: hide`, is not there, so a label on its face over that edge is
// clean; drawn dashed (the default) or faded, it is there, and the label lies on it.
TEST(Lint, InkASurfaceHidesIsJudgedAsItIsDrawn) {
  const fs::path d = scratch("lint-hidden");
  const auto lint = [&](const std::string& name, const std::string& hidden) {
    return lint_scene(d, name, "figure: {size: [400, 300], dpi: 100}\n"
                      "camera: {projection: orthographic, target: [0.5, 0.5, 0.5], elevation: 30, azimuth: -60, height: 2.6}\n",
                      "  - box: {span: [[1, 0, 0], [0, 1, 0], [0, 0, 1]]}\n    opacity: 1\n" + hidden +
                      "  - label: 'q'\n    at: [0, 1, 0.5]\n    placement: center\n");
  };
  const Outcome omitted = lint("omitted", "    hidden: hide\n");
  EXPECT_EQ(omitted.status, 0) << omitted.out;
  EXPECT_EQ(omitted.out, "");
  const Outcome dashed = lint("dashed", "");
  EXPECT_NE(dashed.out.find("dashed.yaml:6:12: warning: label 'q' lies on box at "), std::string::npos) << dashed.out;
  const Outcome faded = lint("faded", "    hidden: faded\n");
  EXPECT_NE(faded.out.find("label 'q' lies on box at"), std::string::npos) << faded.out;
}
}  // namespace

// What -o names, and what a command says when it cannot write there: no file
// that is not what its name says, and every message naming the path at fault.
namespace {

using namespace geofig_cli_test;

const std::string kDualBasis = std::string(GEOFIG_SOURCE_DIR) + "/scenes/dual-basis.yaml";

// Everything in a folder, by name.
std::vector<std::string> entries(const fs::path& dir) {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(dir)) out.push_back(e.path().filename().string());
  std::sort(out.begin(), out.end());
  return out;
}

TEST(Output, AnExtensionThatIsNoFormatIsRefused) {
  const fs::path d = scratch("unknown-extension");
  for (const std::string ext : {".jpg", ".webp", ".eps", ".JPEG"}) {
    const fs::path out = d / ("x" + ext);
    const Outcome r = geofig("render " + kDualBasis + " -o " + out.string());
    EXPECT_EQ(r.status, 1) << ext << ": " << r.err;
    EXPECT_NE(r.err.find("geofig render: error: -o " + out.string() + ": unknown output format '" + ext + "' (png, pdf, svg or pdf_tex"),
              std::string::npos) << r.err;
    EXPECT_EQ(r.out, "") << ext;
    const Outcome sheet = geofig("sheet -o " + out.string());
    EXPECT_EQ(sheet.status, 1) << ext << ": " << sheet.err;
    EXPECT_NE(sheet.err.find("geofig sheet: error: -o " + out.string() + ": unknown output format"), std::string::npos) << sheet.err;
    const Outcome watch = geofig("watch " + kDualBasis + " -o " + out.string());
    EXPECT_EQ(watch.status, 1) << ext << ": " << watch.err;
  }
  EXPECT_TRUE(entries(d).empty()) << "nothing is created for a refused -o";
  // A name with no extension, one ending in /, and a directory already there are directories.
  fs::create_directories(d / "made.v2");
  for (const std::string dir : {"plain", "dotted.d/", "made.v2"}) {
    const Outcome r = geofig("render " + kDualBasis + " -o " + (d / dir).string());
    EXPECT_EQ(r.status, 0) << dir << ": " << r.err;
    EXPECT_TRUE(fs::is_regular_file(d / dir / "dual-basis.png")) << dir;
  }
}

TEST(Output, AnOutputDirectoryThatCannotBeMadeIsNamed) {
  const fs::path d = scratch("not-a-directory");
  std::ofstream(d / "d.yaml") << "draw: []\n";
  const Outcome r = geofig("render " + kDualBasis + " -o " + (d / "d.yaml" / "x.png").string());
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("geofig render: error: cannot create the output directory " + (d / "d.yaml").string() +
                       ": Not a directory"),
            std::string::npos) << r.err;
  const Outcome frames = geofig("animate " + kAnim + " --frames 0:0 -o " + (d / "d.yaml" / "frames").string());
  EXPECT_EQ(frames.status, 2) << frames.err;
  EXPECT_NE(frames.err.find("geofig animate: error: cannot create the output directory " + (d / "d.yaml" / "frames").string() +
                            ": Not a directory"),
            std::string::npos) << frames.err;
  EXPECT_EQ(entries(d), std::vector<std::string>{"d.yaml"});
}

// A write that fails reads the same for a PNG (written by the encoding thread)
// and a PDF or SVG (written at once): the command's error, naming the file.
TEST(Output, AWriteErrorReadsTheSameInEveryFormat) {
  const fs::path d = scratch("write-error");
  for (const std::string ext : {"png", "pdf", "svg"}) {
    const fs::path out = d / ("fig." + ext);
    fs::create_directories(out);  // a directory where the file goes: the rename over it fails, even for root
    const Outcome r = geofig("render " + kDualBasis + " -o " + out.string());
    EXPECT_EQ(r.status, 2) << ext << ": " << r.err;
    EXPECT_EQ(r.err, "geofig render: error: cannot write " + out.string() + ": Is a directory\n") << ext;
    EXPECT_EQ(r.out, "") << "a success line for a file not written";
    EXPECT_TRUE(temporary_files(d).empty()) << ext;
  }
}

// `geofig help CMD` is `geofig CMD --help`, `geofig help` the overview, -V --version.
TEST(Conventions, HelpAndVersionSpelledEveryWay) {
  for (const char* c : {"render", "inspect", "watch", "animate", "check", "accept", "report", "sheet", "lint", "serve"}) {
    const Outcome help = geofig(std::string("help ") + c);
    EXPECT_EQ(help.status, 0) << c << ": " << help.err;
    EXPECT_EQ(help.out, geofig(std::string(c) + " --help").out) << c;
  }
  const Outcome overview = geofig("help");
  EXPECT_EQ(overview.status, 0);
  EXPECT_EQ(overview.out, geofig("--help").out);
  EXPECT_EQ(geofig("help --help").out, overview.out);
  EXPECT_NE(overview.out.find("help [COMMAND]"), std::string::npos) << overview.out;
  const Outcome v = geofig("-V");
  EXPECT_EQ(v.status, 0);
  EXPECT_EQ(v.out.rfind("geofig ", 0), 0u) << v.out;
  EXPECT_EQ(v.out, geofig("--version").out);
  const Outcome misspelt = geofig("help rendr");
  EXPECT_EQ(misspelt.status, 1);
  EXPECT_NE(misspelt.err.find("unknown command 'rendr'; did you mean 'render'?"), std::string::npos) << misspelt.err;
  EXPECT_EQ(geofig("help render watch").status, 1);
}

// A resumed batch that finds every frame made says so, not a rate of nothing.
TEST(Animate, AResumedBatchWithEveryFrameSaysSo) {
  const fs::path d = scratch("all-present");
  const Outcome first = geofig("animate " + kAnim + " --frames 0:3 -o " + d.string());
  ASSERT_EQ(first.status, 0) << first.err;
  EXPECT_NE(first.err.find("4/4 frames, "), std::string::npos) << first.err;
  EXPECT_NE(first.err.find(" frames/s, "), std::string::npos) << first.err;
  const Outcome again = geofig("animate " + kAnim + " --frames 0:3 -o " + d.string());
  ASSERT_EQ(again.status, 0) << again.err;
  EXPECT_NE(again.err.find("\nall 4 frames present, nothing to render\n"), std::string::npos) << again.err;
  EXPECT_EQ(again.err.find("frames/s"), std::string::npos) << "a rate of frames that took no time: " << again.err;
  fs::remove(d / "anim-euler-disc-0002.png");
  const Outcome one = geofig("animate " + kAnim + " --frames 0:3 -o " + d.string());
  ASSERT_EQ(one.status, 0) << one.err;
  EXPECT_NE(one.err.find("4/4 frames (3 present), "), std::string::npos) << one.err;
}

// `name:` on an item: what check's findings and lint call it.
TEST(Names, AnItemsNameIsWhatFindingsAndLintCallIt) {
  const fs::path d = scratch("item-name");
  auto scene = [&](const std::string& file, const std::string& draw) {
    std::ofstream(d / file) << "figure: {size: [400, 300], dpi: 100}\n"
                            << "camera: {projection: orthographic, target: [0, 0], height: 3}\n"
                            << "draw:\n" << draw;
    return (d / file).string();
  };
  const std::string base = scene("base.yaml", "  - segment: [[-1, 0, 0], [1, 0, 0]]\n    name: rod\n  - point: [0, 1, 0]\n");
  const std::string moved = scene("moved.yaml", "  - segment: [[-1, 0.2, 0], [1, 0.2, 0]]\n    name: rod\n  - point: [0, 1, 0]\n");
  const Outcome check = geofig("check " + moved + " --against " + base + " --report " + (d / "report").string());
  EXPECT_EQ(check.status, 1) << check.err;
  EXPECT_NE(check.out.find("; rod (segment at " + moved + ":4:5) "), std::string::npos) << check.out;
  EXPECT_EQ(check.out.find("segment #1"), std::string::npos) << check.out;
  const Outcome lint = geofig("lint " + scene("on.yaml", "  - segment: [[-1, 0, 0], [1, 0, 0]]\n    name: rod\n"
                                                         "  - label: 'xyz'\n    at: [0, 0, 0]\n    placement: center\n"));
  EXPECT_EQ(lint.status, 1);
  EXPECT_NE(lint.out.find("warning: label 'xyz' lies on rod (segment at "), std::string::npos) << lint.out;
  // The parts of a named item that draws several marks: by kind and number,
  // or, drawing a named object, by its fields under the item's name.
  const Outcome parts = geofig("lint " + scene("parts.yaml", "  - basis: [[1, 0, 0], [0, 1, 0], [0, 0, 1]]\n    name: E\n"
                                                             "  - label: 'xyz'\n    at: [0, 0.5, 0]\n    placement: center\n"));
  EXPECT_NE(parts.out.find("lies on E.arrow2 (basis at "), std::string::npos) << parts.out;
  std::ofstream(d / "fields.yaml") << "figure: {size: [400, 300], dpi: 100}\n"
                                      "let:\n  B: {basis: [[1, 0, 0], [0, 1, 0], [0, 0, 1]]}\n"
                                      "draw:\n  - basis: B\n    name: F\n  - label: 'xyz'\n    at: [0, 0.5, 0]\n"
                                      "    placement: center\n";
  const Outcome fields = geofig("lint " + (d / "fields.yaml").string());
  EXPECT_NE(fields.out.find("lies on F.b2 (basis at "), std::string::npos) << fields.out;
  for (const std::string bad : {"'two words'", "'1st'", "'a.b'", "[rod]"}) {
    const Outcome o = geofig("render " + scene("bad.yaml", "  - point: [0, 0, 0]\n    name: " + bad + "\n") + " -o " +
                             (d / "out").string());
    EXPECT_EQ(o.status, 1) << bad;
    EXPECT_NE(o.err.find("bad.yaml:5:11: error: "), std::string::npos) << bad << ": " << o.err;
  }
  EXPECT_FALSE(fs::exists(d / "out" / "bad.png"));
}

}  // namespace
