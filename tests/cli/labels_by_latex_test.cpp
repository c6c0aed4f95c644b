// Labels a PDF leaves to LaTeX (--format pdf_tex) and labels written as text
// (--vector-labels text), as a user meets them: the overlay included in a
// LaTeX document by pdflatex sets each label within 1 pt of where geofig's own
// PDF draws it, in its colour; the text PDF and SVG draw what the outline ones
// draw, and pdftotext finds the labels' words in the PDF.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <regex>
#include <string>
#include <vector>

#include "golden/compare.h"
#include "golden/image.h"
#include "run_pdflatex.h"

namespace {

using namespace geofig_cli_test;

// geofig itself (the namespace of that name is the golden module's).
Outcome run(const std::string& args) { return geofig_cli_test::geofig(args); }

// 900x600 px at 300 dpi: a page of 216x144 bp. Labels of 10 pt, as the
// document's own size, in colours of their own, placed on every side: a
// subscript under an accent, a prime, a fraction, scripts on both sides of
// one letter, a Greek letter.
constexpr double kPageWidthBp = 216, kPageHeightBp = 144;
const char* kScene = R"(figure: {size: [900, 600], dpi: 300, style: {label: 10}}
camera: {projection: orthographic, target: [0, 0], height: 3}
draw:
  - {vector: [1.2, 0.6], color: black}
  - {label: '\vec{b}_1', at: [1.3, 0.8], placement: above_right, color: blue}
  - {label: "x'", at: [-1.4, 0.9], placement: left, color: red}
  - {label: '\frac{1}{2}', at: [-0.3, -0.5], placement: below, color: green}
  - {label: 'p_{ij}^2', at: [1.4, -0.9], placement: below_left, color: orange}
  - {label: '\theta', at: [-1.6, -0.8], placement: above_right, color: purple}
)";

struct LabelColor {
  const char* name;
  int r, g, b;
};

// The ink box of one colour in a raster: the pixels at least half way from
// the paper (white) to that colour, and near the line between them.
struct Box {
  int x0 = 1 << 30, y0 = 1 << 30, x1 = -1, y1 = -1;
  bool empty() const { return x1 < 0; }
};

Box ink_of(const geofig::golden::Pixels& p, const LabelColor& c) {
  Box box;
  const double dr = c.r - 255.0, dg = c.g - 255.0, db = c.b - 255.0, d2 = dr * dr + dg * dg + db * db;
  for (int y = 0; y < p.height; ++y) {
    for (int x = 0; x < p.width; ++x) {
      const uint8_t* q = p.at(x, y);
      const double vr = q[0] - 255.0, vg = q[1] - 255.0, vb = q[2] - 255.0;
      const double t = (vr * dr + vg * dg + vb * db) / d2;
      if (t < 0.5) continue;
      const double er = vr - t * dr, eg = vg - t * dg, eb = vb - t * db;
      if (er * er + eg * eg + eb * eb > 30.0 * 30.0) continue;
      box.x0 = std::min(box.x0, x); box.y0 = std::min(box.y0, y);
      box.x1 = std::max(box.x1, x); box.y1 = std::max(box.y1, y);
    }
  }
  return box;
}

// The palette's colours of the scene's labels (styles/lecture.yaml).
std::vector<LabelColor> label_colors() {
  return {{"blue", 0x1f, 0x5f, 0xbf}, {"red", 0xd6, 0x40, 0x2b}, {"green", 0x2a, 0x9d, 0x3c},
          {"orange", 0xe0, 0x8a, 0x1e}, {"purple", 0x7b, 0x3f, 0xa0}};
}

// pdftocairo's raster of a PDF's first page at `dpi`.
geofig::golden::Pixels raster(const fs::path& pdf, int dpi) {
  const fs::path png = pdf.string() + ".png";
  const std::string cmd = "pdftocairo -png -singlefile -r " + std::to_string(dpi) + " " + pdf.string() + " " +
                          (pdf.string() + ".png").substr(0, png.string().size() - 4);
  EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
  auto p = geofig::golden::read_png(png);
  EXPECT_TRUE(p) << png;
  return p ? *p : geofig::golden::Pixels{};
}

// A scratch folder holding the scene as labels.yaml.
fs::path folder_with_scene(const std::string& name) {
  const fs::path dir = scratch(name);
  std::ofstream(dir / "labels.yaml") << kScene;
  return dir;
}

// geofig render of that scene into `out` (a file or folder of `dir`), with `options`.
Outcome render(const fs::path& dir, const std::string& out, const std::string& options = "") {
  return run("render " + (dir / "labels.yaml").string() + " -o " + (dir / out).string() + options);
}

// A document that ships out the overlay alone on a page of the figure's
// size, its top-left corner at the page's: the page is the figure.
void write_document(const fs::path& tex, const std::string& before_input, double width_bp, double height_bp) {
  std::ofstream(tex) << "\\documentclass{article}\n\\usepackage{graphicx}\n\\usepackage{xcolor}\n\\begin{document}\n"
                     << "\\hoffset=-1in \\voffset=-1in \\pdfpagewidth=" << width_bp << "bp \\pdfpageheight=" << height_bp
                     << "bp\n" << before_input << "\\shipout\\hbox{\\input{fig.pdf_tex}}\n\\end{document}\n";
}

TEST(LabelsByLatex, PdflatexSetsEachLabelWithinAPointOfGeofigsOwn) {
  if (!have("pdflatex") || !have("pdftocairo")) {
    GTEST_SKIP() << "pdflatex (texlive-latex-base) or pdftocairo (poppler-utils) is not installed: the overlay is not compiled";
  }
  const fs::path dir = folder_with_scene("pdf-tex");
  const auto own = render(dir, "own.pdf");
  ASSERT_EQ(own.status, 0) << own.err;
  const auto tex = render(dir, "fig.pdf_tex");
  ASSERT_EQ(tex.status, 0) << tex.err;
  EXPECT_NE(tex.out.find("fig.pdf, " + (dir / "fig.pdf_tex").string()), std::string::npos) << tex.out;
  const std::string overlay = bytes(dir / "fig.pdf_tex");
  EXPECT_NE(overlay.find("\\includegraphics[width=\\unitlength,page=1]{fig.pdf}"), std::string::npos) << overlay;
  EXPECT_NE(overlay.find("{\\smash{$\\frac{1}{2}$}}"), std::string::npos) << overlay;

  write_document(dir / "doc.tex", "", kPageWidthBp, kPageHeightBp);
  std::string log;
  ASSERT_TRUE(pdflatex(dir, "doc.tex", log)) << log;

  // 720 dpi: 10 px a point.
  const auto mine = raster(dir / "own.pdf", 720), bare = raster(dir / "fig.pdf", 720), latex = raster(dir / "doc.pdf", 720);
  ASSERT_EQ(latex.width, mine.width);
  ASSERT_EQ(latex.height, mine.height);
  const double px_per_bp = 10;
  for (const LabelColor& c : label_colors()) {
    const Box g = ink_of(mine, c), l = ink_of(latex, c);
    ASSERT_FALSE(g.empty()) << c.name << ": geofig's PDF draws no label in it";
    EXPECT_TRUE(ink_of(bare, c).empty()) << c.name << ": the PDF under the overlay still draws its label";
    ASSERT_FALSE(l.empty()) << c.name << ": the LaTeX document sets no label in it\n" << overlay;
    EXPECT_LE(std::abs(l.x0 - g.x0), px_per_bp) << c.name << " left edge";
    EXPECT_LE(std::abs(l.x1 - g.x1), px_per_bp) << c.name << " right edge";
    EXPECT_LE(std::abs(l.y0 - g.y0), px_per_bp) << c.name << " top edge";
    EXPECT_LE(std::abs(l.y1 - g.y1), px_per_bp) << c.name << " bottom edge";
  }
  // The line art is the PDF's own, under the labels.
  const Box black = ink_of(latex, {"black", 0, 0, 0}), black_own = ink_of(mine, {"black", 0, 0, 0});
  EXPECT_LE(std::abs(black.x0 - black_own.x0), 2);
  EXPECT_LE(std::abs(black.x1 - black_own.x1), 2);
}

// \def\geofigwidth scales the drawing and the places of the labels, not their type.
TEST(LabelsByLatex, GeofigwidthScalesTheDrawingAndNotTheLabels) {
  if (!have("pdflatex") || !have("pdftocairo")) {
    GTEST_SKIP() << "pdflatex (texlive-latex-base) or pdftocairo (poppler-utils) is not installed: the overlay is not compiled";
  }
  const fs::path dir = folder_with_scene("pdf-tex-width");
  ASSERT_EQ(render(dir, "fig.pdf_tex").status, 0);
  write_document(dir / "natural.tex", "", kPageWidthBp, kPageHeightBp);
  write_document(dir / "double.tex", "\\def\\geofigwidth{" + std::to_string(2 * kPageWidthBp) + "bp}", 2 * kPageWidthBp,
                 2 * kPageHeightBp);
  std::string log;
  ASSERT_TRUE(pdflatex(dir, "natural.tex", log)) << log;
  ASSERT_TRUE(pdflatex(dir, "double.tex", log)) << log;
  const auto natural = raster(dir / "natural.pdf", 720), twice = raster(dir / "double.pdf", 720);
  ASSERT_EQ(twice.width, 2 * natural.width);
  // Each label's reference point, from its \put (units of the figure's width,
  // y up), in the natural page's pixels at 720 dpi (y down), in the scene's order.
  const double px_per_bp = 10, width_px = kPageWidthBp * px_per_bp, height_px = kPageHeightBp * px_per_bp;
  const std::string overlay = bytes(dir / "fig.pdf_tex");
  const std::regex put(R"(\\put\(([0-9.]+),([0-9.]+)\)\{\\color)");
  std::vector<std::pair<double, double>> refs;
  for (auto m = std::sregex_iterator(overlay.begin(), overlay.end(), put); m != std::sregex_iterator(); ++m) {
    refs.push_back({std::stod((*m)[1]) * width_px, height_px - std::stod((*m)[2]) * width_px});
  }
  const auto colors = label_colors();
  ASSERT_EQ(refs.size(), colors.size()) << overlay;
  for (size_t k = 0; k < colors.size(); ++k) {
    const LabelColor& c = colors[k];
    const Box n = ink_of(natural, c), d = ink_of(twice, c);
    ASSERT_FALSE(n.empty() || d.empty()) << c.name;
    // The label keeps its size and moves with its reference point, which doubles.
    EXPECT_LE(std::abs((d.x0 - n.x0) - refs[k].first), px_per_bp) << c.name << " left edge";
    EXPECT_LE(std::abs((d.x1 - n.x1) - refs[k].first), px_per_bp) << c.name << " right edge";
    EXPECT_LE(std::abs((d.y0 - n.y0) - refs[k].second), px_per_bp) << c.name << " top edge";
    EXPECT_LE(std::abs((d.y1 - n.y1) - refs[k].second), px_per_bp) << c.name << " bottom edge";
  }
}

TEST(LabelsByLatex, PdfAndPdfTexTogetherAreRefusedAndWriteNothing) {
  const fs::path dir = folder_with_scene("pdf-tex-clash");
  const auto r = render(dir, "out", " --format pdf,pdf_tex");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("pdf and pdf_tex both write FIG.pdf"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "out" / "labels.pdf"));
  std::ofstream(dir / "both.yaml") << std::string(kScene).replace(std::string(kScene).find("style"), 0, "formats: [pdf, pdf_tex], ");
  const auto s = run("render " + (dir / "both.yaml").string() + " -o " + (dir / "out").string());
  EXPECT_EQ(s.status, 1);
  EXPECT_NE(s.err.find("both.yaml: error: formats: pdf and pdf_tex both write"), std::string::npos) << s.err;
  EXPECT_FALSE(fs::exists(dir / "out" / "both.pdf"));
}

// Both files or neither: an overlay whose PDF could not be written is not left behind.
TEST(LabelsByLatex, AnUnwritablePdfLeavesNoOverlay) {
  const fs::path dir = folder_with_scene("pdf-tex-unwritable");
  fs::create_directories(dir / "out" / "labels.pdf");  // a folder where the PDF goes: its rename fails
  const auto r = render(dir, "out", " --format pdf_tex");
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("cannot write"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "out" / "labels.pdf_tex"));
  EXPECT_TRUE(temporary_files(dir / "out").empty());
}

// The text figure's raster against the outline figure's, in the vector tier a
// PDF or SVG is held to against its PNG golden, with `real_per_label` real
// pixels allowed for each label: a viewer may set text glyphs at whole pixels
// (pdftocairo's Cairo 1.16 does: its glyph cache has no sub-pixel positions),
// up to half a pixel from where the same outline filled as a path lies.
void expect_same_look(const geofig::golden::Pixels& text, const geofig::golden::Pixels& outlines, long real_per_label) {
  ASSERT_EQ(text.width, outlines.width);
  ASSERT_EQ(text.height, outlines.height);
  auto tier = geofig::golden::vector_thresholds({});
  tier.vector_max_real_pixels = tier.max_real_pixels = real_per_label * long(label_colors().size());
  const auto c = geofig::golden::compare(text, outlines, tier);
  EXPECT_TRUE(c.passes(tier, long(text.width) * text.height))
      << c.real << " real, " << c.shift << " shift, " << c.noise << " noise pixels";
}

TEST(LabelsAsText, PdftotextFindsTheLabelsAndTheTextPdfLooksAsTheOutlineOne) {
  if (!have("pdftotext") || !have("pdftocairo")) GTEST_SKIP() << "poppler-utils is not installed";
  const fs::path dir = folder_with_scene("labels-as-text");
  ASSERT_EQ(render(dir, "outlines.pdf").status, 0);
  const auto t = render(dir, "text.pdf", " --vector-labels text");
  ASSERT_EQ(t.status, 0) << t.err;
  const std::string words = command_output("pdftotext -raw " + (dir / "text.pdf").string() + " -");
  const std::string none = command_output("pdftotext -raw " + (dir / "outlines.pdf").string() + " -");
  for (const char* w : {"b1", "x", "θ", "p"}) EXPECT_NE(words.find(w), std::string::npos) << w << " in:\n" << words;
  EXPECT_EQ(none.find('x'), std::string::npos) << "the outline PDF has no text:\n" << none;
  expect_same_look(raster(dir / "text.pdf", 300), raster(dir / "outlines.pdf", 300), 24);
  // The same glyphs at the same places: at 1200 dpi each label's ink box is
  // the outline one's within a pixel (0.06 pt), the viewer's rounding.
  const auto fine_text = raster(dir / "text.pdf", 1200), fine_outlines = raster(dir / "outlines.pdf", 1200);
  for (const LabelColor& c : label_colors()) {
    const Box tb = ink_of(fine_text, c), o = ink_of(fine_outlines, c);
    ASSERT_FALSE(tb.empty()) << c.name;
    EXPECT_LE(std::abs(tb.x0 - o.x0), 1) << c.name;
    EXPECT_LE(std::abs(tb.x1 - o.x1), 1) << c.name;
    EXPECT_LE(std::abs(tb.y0 - o.y0), 1) << c.name;
    EXPECT_LE(std::abs(tb.y1 - o.y1), 1) << c.name;
  }
}

TEST(LabelsAsText, TheTextSvgLooksAsTheOutlineOne) {
  if (!have("rsvg-convert")) GTEST_SKIP() << "rsvg-convert (librsvg2-bin) is not installed";
  const fs::path dir = folder_with_scene("labels-as-text-svg");
  ASSERT_EQ(render(dir, "outlines.svg").status, 0);
  ASSERT_EQ(render(dir, "text.svg", " --vector-labels text").status, 0);
  for (const char* name : {"outlines", "text"}) {
    const std::string cmd = "rsvg-convert -o " + (dir / (std::string(name) + ".png")).string() + " " + (dir / (std::string(name) + ".svg")).string();
    ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  }
  const auto a = geofig::golden::read_png(dir / "outlines.png"), b = geofig::golden::read_png(dir / "text.png");
  ASSERT_TRUE(a && b);
  expect_same_look(*b, *a, 0);  // librsvg draws Cairo's glyph symbols as paths: the very same outlines
  const std::string svg = bytes(dir / "text.svg");
  for (const char* w : {">b1</text>", ">x′</text>", ">θ</text>"}) EXPECT_NE(svg.find(w), std::string::npos) << w;
}

TEST(LabelsAsText, AnUnknownWordIsRefused) {
  const fs::path dir = folder_with_scene("labels-as-text-bad");
  const auto r = render(dir, "x.pdf", " --vector-labels glyphs");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("--vector-labels glyphs: a PDF's or SVG's labels are outlines (the default) or text"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "x.pdf"));
}

}  // namespace
