// The renderer on llvmpipe: goldens per back end, limits, PNG output, and
// properties of the passes checked on pixels.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <iterator>
#include <numbers>

#include "figure/label_sheet.h"
#include "figure/primitive_sheet_labels.h"
#include "draw/primitive_sheet.h"
#include "draw/tessellate.h"
#include "figure/theme.h"
#include "figure/typeset_label.h"
#include "golden_check.h"
#include "render/renderer.h"

namespace geofig::render {
namespace {

using draw::Vec3;

TEST(Renderer, PrimitiveSheetOsmesa) {
  Renderer r(Backend::osmesa);
  const auto list = figure::typeset_primitive_sheet(typeset::Typesetter());
  test::expect_matches_golden(r.render(list).image, list.dpi, "primitive-sheet");
}

TEST(Renderer, PrimitiveSheetEgl) {
  Renderer r(Backend::egl);
  const auto list = figure::typeset_primitive_sheet(typeset::Typesetter());
  test::expect_matches_golden(r.render(list).image, list.dpi, "primitive-sheet");
}

TEST(Renderer, LabelSheet) {
  Renderer r(Backend::osmesa);
  const auto list = figure::label_sheet(typeset::Typesetter());
  test::expect_matches_golden(r.render(list).image, list.dpi, "label-sheet");
}

// The label sheet in each font a style can choose besides the default, each
// its own golden (label-sheet-NAME).
class LabelSheetInFont : public testing::TestWithParam<const char*> {};

TEST_P(LabelSheetInFont, MatchesItsGolden) {
  const auto chosen = typeset::choose_font(GetParam(), ".");
  ASSERT_TRUE(std::holds_alternative<typeset::FontFaces>(chosen)) << std::get<std::string>(chosen);
  Renderer r(Backend::osmesa);
  const auto list = figure::label_sheet(typeset::Typesetter(), &std::get<typeset::FontFaces>(chosen));
  test::expect_matches_golden(r.render(list).image, list.dpi, std::string("label-sheet-") + GetParam());
}

INSTANTIATE_TEST_SUITE_P(Fonts, LabelSheetInFont, testing::Values("pagella", "termes", "bonum", "schola", "dejavu", "sans"));

// The primitive sheet in each theme, each its own golden (primitive-sheet-NAME).
class PrimitiveSheetInTheme : public testing::TestWithParam<std::pair<scene::Theme, const char*>> {};

TEST_P(PrimitiveSheetInTheme, MatchesItsGolden) {
  Renderer r(Backend::osmesa);
  auto list = figure::typeset_primitive_sheet(typeset::Typesetter());
  figure::apply_theme(GetParam().first, list);
  test::expect_matches_golden(r.render(list).image, list.dpi, std::string("primitive-sheet-") + GetParam().second);
}

INSTANTIATE_TEST_SUITE_P(Themes, PrimitiveSheetInTheme,
                         testing::Values(std::pair{scene::Theme::dark, "dark"}, std::pair{scene::Theme::print, "print"},
                                         std::pair{scene::Theme::colorblind, "colorblind"}),
                         [](const auto& p) { return std::string(p.param.second); });

TEST(Limits, OversizedImageIsAClearError) {
  draw::DrawList list;
  list.width_px = 20000;
  list.height_px = 100;
  const auto why = check_limits(list, RenderSettings{});
  ASSERT_TRUE(why);
  EXPECT_NE(why->find("16384"), std::string::npos) << *why;
  Renderer r(Backend::osmesa);
  try {
    r.render(list);
    FAIL() << "rendered an image over the limit";
  } catch (const RenderError& e) {
    EXPECT_NE(std::string(e.what()).find("16384"), std::string::npos) << e.what();
  }
  RenderSettings ss;
  ss.supersample = 2;
  list.width_px = 9000;
  EXPECT_TRUE(check_limits(list, ss)) << "9000 px supersampled twice is over the limit too";
}

TEST(Limits, ImpossibleSampleCountIsAClearError) {
  draw::DrawList list;
  RenderSettings s;
  s.msaa = 8;
  const auto why = check_limits(list, s);
  ASSERT_TRUE(why);
  EXPECT_NE(why->find("4 samples at most"), std::string::npos) << *why;
  s.msaa = 4;
  s.supersample = 5;
  EXPECT_TRUE(check_limits(list, s));
  s.supersample = 1;
  EXPECT_FALSE(check_limits(list, s));
  list.dpi = 0;
  EXPECT_TRUE(check_limits(list, s));
}

draw::DrawList one_panel(int w, int h) {
  draw::DrawList list;
  list.width_px = w;
  list.height_px = h;
  list.dpi = 150;
  draw::Camera cam;
  cam.eye = Vec3(0, -6, 0);
  cam.target = Vec3::Zero();
  cam.fov_y_deg = 30;
  list.panels.push_back(draw::full_image_panel(list, cam));
  return list;
}


TEST(Passes, HiddenLineIsDashedBehindAnOpaqueSphere) {
  auto list = one_panel(300, 300);
  auto& p = list.panels[0];
  draw::Mesh ball = draw::sphere(Vec3::Zero(), 0.8, 48);
  ball.color = draw::Rgba{0.9f, 0.6f, 0.3f, 1};
  p.meshes.push_back(ball);
  draw::Polyline l;  // horizontal, behind the sphere's centre, sticking out on both sides
  l.points = {Vec3(-1.5, 0.5, 0), Vec3(1.5, 0.5, 0)};
  l.width_pt = 2;
  l.hidden = draw::HiddenStyle::dashed;
  p.polylines.push_back(l);
  Renderer r(Backend::osmesa);
  const Image img = r.render(list).image;
  // Outside the sphere the line is solid ink; behind it, dashes: both dark and
  // sphere-coloured pixels along the row.
  const int y = img.height / 2;
  int outside_ink = 0, inside_dark = 0, inside_surface = 0;
  for (int x = 0; x < img.width; ++x) {
    const uint8_t* q = img.pixel(x, y);
    const bool dark = q[0] < 80 && q[1] < 80 && q[2] < 80;
    const double dx = (x - img.width / 2.0) / (img.width / 2.0);
    if (std::abs(dx) > 0.75 && std::abs(dx) < 0.85) outside_ink += dark;
    if (std::abs(dx) < 0.4) (dark ? inside_dark : inside_surface) += 1;
  }
  EXPECT_GT(outside_ink, 10);
  EXPECT_GT(inside_dark, 8) << "the hidden part is drawn";
  EXPECT_GT(inside_surface, 8) << "the hidden part has gaps";
}

TEST(Passes, TranslucentOverlapDoesNotDependOnDrawOrder) {
  auto make = [](bool swap) {
    auto list = one_panel(200, 160);
    draw::Mesh a = draw::parallelogram(Vec3(-1, 0.3, -0.8), Vec3(1.6, -0.6, 0), Vec3(0, 0, 1.6));
    a.color = draw::Rgba{0.2f, 0.4f, 0.9f, 0.5f};
    a.shading = draw::Shading::unlit;
    draw::Mesh b = draw::parallelogram(Vec3(-0.6, -0.4, -0.8), Vec3(1.6, 0.9, 0), Vec3(0, 0, 1.6));
    b.color = draw::Rgba{0.9f, 0.7f, 0.2f, 0.5f};
    b.shading = draw::Shading::unlit;
    auto& m = list.panels[0].meshes;
    if (swap) m = {b, a};
    else m = {a, b};
    return list;
  };
  Renderer r(Backend::osmesa);
  const Image one = r.render(make(false)).image;
  const Image two = r.render(make(true)).image;
  EXPECT_EQ(one.rgba, two.rgba);
}

TEST(Passes, InkBehindATranslucentSurfaceIsDimmedNotHidden) {
  auto list = one_panel(200, 200);
  auto& p = list.panels[0];
  draw::Mesh wall = draw::parallelogram(Vec3(-2, -0.5, -2), Vec3(4, 0, 0), Vec3(0, 0, 4));
  wall.color = draw::Rgba{1, 1, 1, 0.5f};
  wall.shading = draw::Shading::unlit;
  p.meshes.push_back(wall);
  draw::Polyline behind, front;
  behind.points = {Vec3(-1, 1, 0.3), Vec3(1, 1, 0.3)};
  front.points = {Vec3(-1, -1, -0.3), Vec3(1, -1, -0.3)};
  behind.width_pt = front.width_pt = 3;
  p.polylines = {behind, front};
  Renderer r(Backend::osmesa);
  const Image img = r.render(list).image;
  auto darkest_in_rows = [&](int y0, int y1) {
    int d = 255;
    for (int y = y0; y < y1; ++y) d = std::min(d, int(img.pixel(img.width / 2, y)[0]));
    return d;
  };
  const int behind_dark = darkest_in_rows(img.height / 2 - 40, img.height / 2 - 2);
  const int front_dark = darkest_in_rows(img.height / 2 + 2, img.height / 2 + 40);
  EXPECT_LT(front_dark, 20) << "the line in front is full ink";
  EXPECT_GT(behind_dark, 100) << "the line behind shows through, dimmed by the white wall";
  EXPECT_LT(behind_dark, 160) << "…but it is not hidden";
}

TEST(Labels, ClippedAtTheEdgeWarns) {
  auto list = one_panel(200, 100);
  draw::Label l;
  l.text = "x";
  l.anchor = Vec3(0, 0, 0);
  l.placement = draw::Anchor::center;
  l.bitmap = std::get<draw::LabelBitmap>(figure::typeset_label(typeset::Typesetter(), "\\vec{x}", 12, list.dpi));
  list.panels[0].labels.push_back(l);
  Renderer r(Backend::osmesa);
  EXPECT_TRUE(r.render(list).warnings.empty()) << "a label in the middle fits";
  list.panels[0].labels[0].anchor = Vec3(0, 0, 2.0);  // near the top edge
  const auto w = r.render(list).warnings;
  ASSERT_EQ(w.size(), 1u);
  EXPECT_NE(w[0].find("clipped"), std::string::npos) << w[0];
}

TEST(Png, SameListSameBytesWithPhys) {
  Renderer r(Backend::osmesa);
  const auto list = draw::primitive_sheet();
  const auto a = encode_png(r.render(list).image, 300);
  const auto b = encode_png(r.render(list).image, 300);
  EXPECT_EQ(a, b);
  const std::string s(a.begin(), a.end());
  const auto at = s.find("pHYs");
  ASSERT_NE(at, std::string::npos);
  const auto u32 = [&](size_t i) {
    return uint32_t(uint8_t(s[i])) << 24 | uint32_t(uint8_t(s[i + 1])) << 16 | uint32_t(uint8_t(s[i + 2])) << 8 |
           uint8_t(s[i + 3]);
  };
  EXPECT_EQ(u32(at + 4), 11811u);  // 300 dpi in pixels per metre
  EXPECT_EQ(s[at + 12], 1);
  EXPECT_EQ(s.find("tIME"), std::string::npos);
}

TEST(Png, AtomicWriteAndTextChunks) {
  const auto dir = std::filesystem::path(GEOFIG_BINARY_DIR) / "test-output" / "atomic";
  std::filesystem::create_directories(dir);
  Image img{2, 2, std::vector<uint8_t>(16, 200)};
  write_file_atomically(dir / "a.png", encode_png(img, 72, {{"geofig-scene", "abc"}}));
  EXPECT_EQ(read_png_text(dir / "a.png").at("geofig-scene"), "abc");
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    EXPECT_EQ(e.path().string().find(".tmp-"), std::string::npos) << e.path();
  }
  EXPECT_THROW(write_file_atomically(dir / "no" / "such" / "dir.png", encode_png(img, 72)), RenderError);
}

// Runs the geofig executable with an environment prefix; returns its exit status.
int run_geofig(const std::string& env, const std::string& args, const std::string& stderr_file) {
  const std::string cmd = env + " " + GEOFIG_EXE + " " + args + " >/dev/null 2>" + stderr_file;
  const int status = std::system(cmd.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST(Process, ThreadCountDoesNotChangePixels) {
  const auto dir = std::filesystem::path(GEOFIG_BINARY_DIR) / "test-output" / "threads";
  std::filesystem::create_directories(dir);
  std::string digests[3];
  const char* counts[3] = {"1", "2", "0"};
  for (int i = 0; i < 3; ++i) {
    const auto png = dir / (std::string("sheet-") + counts[i] + ".png");
    ASSERT_EQ(run_geofig(std::string("LP_NUM_THREADS=") + counts[i], "sheet -o " + png.string(), "/dev/null"), 0);
    const auto px = golden::read_png(png);
    ASSERT_TRUE(px);
    digests[i] = golden::digest(*px);
  }
  EXPECT_EQ(digests[0], digests[1]);
  EXPECT_EQ(digests[0], digests[2]);
}

TEST(Process, UnknownGalliumDriverIsReplacedNotCrashing) {
  const auto dir = std::filesystem::path(GEOFIG_BINARY_DIR) / "test-output";
  const auto err = dir / "gallium.err";
  ASSERT_EQ(run_geofig("GALLIUM_DRIVER=no-such-driver", "sheet -o " + (dir / "gallium.png").string(), err.string()), 0);
  std::ifstream in(err);
  const std::string text((std::istreambuf_iterator<char>(in)), {});
  EXPECT_NE(text.find("GALLIUM_DRIVER=no-such-driver is not supported"), std::string::npos) << text;
  ASSERT_EQ(run_geofig("GALLIUM_DRIVER=softpipe", "sheet --backend egl -o " + (dir / "gallium2.png").string(), err.string()), 0);
}

TEST(Process, DrawUseLlvmOffIsIgnoredNotCrashing) {
  const auto dir = std::filesystem::path(GEOFIG_BINARY_DIR) / "test-output";
  const auto err = dir / "draw-llvm.err";
  for (const char* backend : {"osmesa", "egl"}) {
    ASSERT_EQ(run_geofig("DRAW_USE_LLVM=false", std::string("sheet --backend ") + backend + " -o " +
                                                    (dir / "draw-llvm.png").string(), err.string()), 0) << backend;
    std::ifstream in(err);
    const std::string text((std::istreambuf_iterator<char>(in)), {});
    EXPECT_NE(text.find("DRAW_USE_LLVM=false is not supported"), std::string::npos) << text;
  }
}

TEST(Process, UnwritableOutputIsAnEnvironmentError) {
  EXPECT_EQ(run_geofig("", "sheet -o /proc/no/such.png", "/dev/null"), 2);
}


// A see-through paper: the same figure as on white where it is opaque, alpha 0
// where nothing is drawn, and the ink's own colour (not the paper's) at the
// antialiased edges; the crop keeps what is drawn and the margin.
// A list of one panel looking down -z at the xy plane, `height` units tall.
draw::DrawList front_view(int width, int height_px, double dpi, double height) {
  draw::DrawList list;
  list.width_px = width;
  list.height_px = height_px;
  list.dpi = dpi;
  draw::Camera cam;
  cam.projection = draw::Projection::orthographic;
  cam.eye = Vec3(0, 0, 5);
  cam.up = Vec3(0, 1, 0);
  cam.ortho_height = height;
  list.panels.push_back(draw::full_image_panel(list, cam));
  return list;
}

TEST(Canvas, TransparentPaperAndCropToContent) {
  draw::DrawList list = front_view(200, 120, 72, 6);
  draw::Panel& p = list.panels[0];
  draw::Polyline l;
  l.points = {Vec3(-1, 0, 0), Vec3(1, 0.5, 0)};
  l.width_pt = 3;
  l.color = draw::Rgba{0.1f, 0.2f, 0.8f, 1};
  p.polylines.push_back(l);
  Renderer r(Backend::osmesa);
  const Image on_white = r.render(list).image;
  list.background = draw::Rgba{1, 1, 1, 0};
  const Image clear = r.render(list).image;
  ASSERT_EQ(clear.width, 200);
  EXPECT_EQ(clear.pixel(0, 0)[3], 0);
  EXPECT_EQ(clear.pixel(100, 55)[3], 255);
  int edges = 0;
  for (int y = 0; y < clear.height; ++y) {
    for (int x = 0; x < clear.width; ++x) {
      const uint8_t* q = clear.pixel(x, y);
      if (q[3] == 255) {
        for (int c = 0; c < 3; ++c) EXPECT_NEAR(q[c], on_white.pixel(x, y)[c], 1);
      } else if (q[3] > 40) {
        ++edges;
        EXPECT_GT(q[2], 2 * q[0]) << "an edge pixel is the stroke's blue, not faded to white";
      }
    }
  }
  EXPECT_GT(edges, 10);
  list.crop_margin_px = 4;
  const auto cropped_result = r.render(list).image;
  // The stroke spans 2 x 0.5 units of 20 px each, plus its width and the margin.
  EXPECT_NEAR(cropped_result.width, 40 + 3 + 8, 3);
  EXPECT_NEAR(cropped_result.height, 10 + 3 + 8, 3);
}


// A line behind a translucent plane, when asked, is drawn in its hidden style
// (dashed) where the plane covers it, and solid where nothing does.
TEST(HiddenLines, BehindTranslucentSurfacesWhenAsked) {
  draw::DrawList list = front_view(400, 200, 144, 2);
  draw::Panel& p = list.panels[0];
  draw::Mesh glass = draw::parallelogram(Vec3(-2, -1, 0), Vec3(2, 0, 0), Vec3(0, 2, 0));  // the left half, x < 0
  glass.color = draw::Rgba{0.5f, 0.7f, 0.9f, 0.3f};
  glass.shading = draw::Shading::unlit;
  p.meshes.push_back(glass);
  draw::Polyline l;
  l.points = {Vec3(-1.8, 0, -1), Vec3(1.8, 0, -1)};  // behind the glass on the left
  l.width_pt = 1.5f;
  l.hidden = draw::HiddenStyle::dashed;
  p.polylines.push_back(l);
  Renderer r(Backend::osmesa);
  auto gaps = [&](const Image& im, int x0, int x1) {  // pixels of the line's row that are not ink
    int n = 0;
    for (int x = x0; x < x1; ++x) n += im.pixel(x, 100)[0] > 100;
    return n;
  };
  const Image plain = r.render(list).image;
  EXPECT_EQ(gaps(plain, 30, 190), 0) << "by default a line shows through translucent surfaces";
  list.panels[0].polylines[0].hidden_behind_translucent = true;
  const Image asked = r.render(list).image;
  EXPECT_GT(gaps(asked, 30, 190), 30) << "dashed behind the glass";
  EXPECT_EQ(gaps(asked, 210, 370), 0) << "solid where nothing covers it";
}

}  // namespace
}  // namespace geofig::render
