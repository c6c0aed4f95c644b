// The notes' figures on the page and on the slide, as a lecturer includes
// them: every figure of scenes/ (the animations aside, which go to slides and
// the web as videos) rendered as PDF and set by pdflatex with
// \includegraphics and no width, in an 11 pt A4 article — no overfull box in
// the log, and each figure's box no wider than \textwidth — and on a beamer
// 16:9 frame of its own at scale=0.9, the one option the README gives for
// slides, again with no overfull box.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "run_pdflatex.h"

namespace {

using namespace geofig_cli_test;

const fs::path kScenes = fs::path(GEOFIG_SOURCE_DIR) / "scenes";

// The notes' figures: the scenes of scenes/, less the animations (a top-level
// `animate:`), by stem, in order.
std::vector<std::string> notes_figures() {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(kScenes)) {
    if (e.path().extension() != ".yaml") continue;
    const std::string text = "\n" + bytes(e.path());
    if (text.find("\nanimate:") == std::string::npos) out.push_back(e.path().stem().string());
  }
  std::sort(out.begin(), out.end());
  return out;
}

// Every notes' figure rendered as <stem>.pdf into `dir`, in one run of geofig.
void render_notes_figures(const fs::path& dir, const std::vector<std::string>& stems) {
  std::string scenes;
  for (const auto& s : stems) scenes += " " + (kScenes / (s + ".yaml")).string();
  const Outcome o = geofig("render" + scenes + " --format pdf -o " + dir.string() + "/");
  ASSERT_EQ(o.status, 0) << o.err;
  for (const auto& s : stems) ASSERT_TRUE(fs::exists(dir / (s + ".pdf"))) << s;
}

// TeX lengths that the document wrote with \typeout{<tag> <name> <length>pt}, by name.
std::map<std::string, double> typed_lengths(const std::string& log, const std::string& tag) {
  std::map<std::string, double> out;
  const std::regex line("^" + tag + " (\\S+) ([0-9.]+)pt$");
  std::istringstream in(log);
  for (std::string l; std::getline(in, l);) {
    std::smatch m;
    if (std::regex_match(l, m, line)) out[m[1]] = std::stod(m[2]);
  }
  return out;
}

TEST(NotesOnThePage, EveryFigureFitsAnElevenPointA4ArticleWithNoWidthGiven) {
  if (!have("pdflatex")) GTEST_SKIP() << "pdflatex (texlive-latex-base) is not installed: the article is not compiled";
  const fs::path dir = scratch("notes-article");
  const std::vector<std::string> stems = notes_figures();
  ASSERT_GE(stems.size(), 20u) << "the notes' figures are in scenes/";
  render_notes_figures(dir, stems);
  std::ofstream tex(dir / "article.tex");
  tex << "\\documentclass[11pt,a4paper]{article}\n\\usepackage{graphicx}\n\\begin{document}\n"
      << "\\typeout{geofig-page textwidth \\the\\textwidth}\n";
  for (const auto& s : stems) {
    tex << "\\begin{center}\n\\includegraphics{" << s << "}\n\\end{center}\n"
        << "\\sbox0{\\includegraphics{" << s << "}}\\typeout{geofig-figure " << s << " \\the\\wd0}\n";
  }
  tex << "\\end{document}\n";
  tex.close();
  std::string console;
  ASSERT_TRUE(pdflatex(dir, "article.tex", console)) << console;
  const std::string log = bytes(dir / "article.log");
  EXPECT_EQ(overfull_boxes(log), std::vector<std::string>{}) << "in " << (dir / "article.log");
  const auto page = typed_lengths(log, "geofig-page");
  ASSERT_EQ(page.count("textwidth"), 1u) << log;
  EXPECT_DOUBLE_EQ(page.at("textwidth"), 360) << "an 11 pt article on A4";
  const auto widths = typed_lengths(log, "geofig-figure");
  for (const auto& s : stems) {
    ASSERT_EQ(widths.count(s), 1u) << s << " was not set";
    EXPECT_LE(widths.at(s), page.at("textwidth")) << s << " is wider than the text";
  }
}

// A figure as wide as an article's text is at most 360 x 270 TeX pt (its
// 4:3 canvas, cut to what it draws, or a height given below that); a beamer
// 16:9 frame's text is 398 x 252 pt, so at 90 % (324 x 243 pt) every one fits.
TEST(NotesOnThePage, EveryFigureFitsABeamerSixteenByNineFrameAtNinetyPercent) {
  if (!have("pdflatex") || !tex_has("beamer.cls")) {
    GTEST_SKIP() << "pdflatex with beamer (texlive-latex-recommended) is not installed: the slides are not compiled";
  }
  const fs::path dir = scratch("notes-slides");
  const std::vector<std::string> stems = notes_figures();
  render_notes_figures(dir, stems);
  std::ofstream tex(dir / "slides.tex");
  tex << "\\documentclass[aspectratio=169]{beamer}\n\\begin{document}\n";
  for (const auto& s : stems) tex << "\\begin{frame}\n\\centering\n\\includegraphics[scale=0.9]{" << s << "}\n\\end{frame}\n";
  tex << "\\end{document}\n";
  tex.close();
  std::string console;
  ASSERT_TRUE(pdflatex(dir, "slides.tex", console)) << console;
  EXPECT_EQ(overfull_boxes(bytes(dir / "slides.log")), std::vector<std::string>{}) << "in " << (dir / "slides.log");
  // "Output written on slides.pdf (20 pages, …)": a frame per figure, none broken over two.
  EXPECT_NE(console.find("(" + std::to_string(stems.size()) + " pages"), std::string::npos) << console;
}

}  // namespace
