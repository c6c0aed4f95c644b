// A figure's alt text read back from each file it is written as: the PNG's
// iTXt Description, the SVG's role, <title> and <desc>, the PDF's Title and
// Subject (poppler's pdfinfo); and geofig lint --alt naming figures without.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstdio>
#include <map>

#include "run_geofig.h"

namespace {

using namespace geofig_cli_test;

constexpr const char* kAlt = "The dual basis b* of a basis b: each b*_i is perpendicular to the other two b_j & <no> other.";

fs::path alt_scene(const fs::path& dir) {
  const fs::path p = dir / "alt.yaml";
  std::ofstream(p) << "figure: {size: [300, 200], dpi: 100, alt: '" << kAlt << "'}\n"
                   << "panels:\n"
                   << "  - {tag: '(a)', alt: 'Three vectors — the basis.', draw: [{point: [0, 0, 0]}]}\n"
                   << "  - {draw: [{point: [1, 0, 0]}]}\n";
  return p;
}

const std::string kDescription = std::string(kAlt) + " (a) Three vectors — the basis.";

// The iTXt chunks of a PNG, keyword to text (uncompressed ones, as geofig writes them).
std::map<std::string, std::string> itxt(const fs::path& png) {
  const std::string b = bytes(png);
  std::map<std::string, std::string> out;
  for (size_t at = 8; at + 12 <= b.size();) {
    const std::uint32_t n = be32(b, at);
    if (b.compare(at + 4, 4, "iTXt") == 0) {
      const std::string data = b.substr(at + 8, n);
      const size_t key_end = data.find('\0');
      // keyword \0 flag method language \0 translated \0 text
      const size_t language_end = data.find('\0', key_end + 3);
      const size_t translated_end = data.find('\0', language_end + 1);
      if (data[key_end + 1] == 0) out[data.substr(0, key_end)] = data.substr(translated_end + 1);
    }
    at += 12 + size_t(n);
  }
  return out;
}

TEST(AltText, InThePngSvgAndPdf) {
  const fs::path dir = scratch("alt-text");
  const Outcome o = geofig("render " + alt_scene(dir).string() + " --format png,svg,pdf -o " + dir.string());
  ASSERT_EQ(o.status, 0) << o.err;
  const auto text = itxt(dir / "alt.png");
  ASSERT_TRUE(text.count("Description")) << "no iTXt Description";
  EXPECT_EQ(text.at("Description"), kDescription);  // UTF-8 kept: the em dash
  EXPECT_EQ(text.at("Title"), kAlt);

  const std::string svg = bytes(dir / "alt.svg");
  const size_t root = svg.find("<svg");
  ASSERT_NE(root, std::string::npos);
  EXPECT_NE(svg.substr(root, svg.find('>', root) - root).find(" role=\"img\""), std::string::npos) << svg.substr(root, 300);
  const std::string escaped_alt = "The dual basis b* of a basis b: each b*_i is perpendicular to the other two b_j &amp; &lt;no&gt; other.";
  EXPECT_NE(svg.find("<title>" + escaped_alt + "</title>"), std::string::npos) << svg.substr(root, 600);
  EXPECT_NE(svg.find("<desc>" + escaped_alt + " (a) Three vectors — the basis.</desc>"), std::string::npos);
  if (std::system("command -v rsvg-convert >/dev/null 2>&1") == 0) {  // still an SVG a renderer reads
    EXPECT_EQ(std::system(("rsvg-convert -o " + (dir / "alt-svg.png").string() + " " + (dir / "alt.svg").string()).c_str()), 0);
  }

  if (std::system("command -v pdfinfo >/dev/null 2>&1") != 0) GTEST_SKIP() << "pdfinfo (poppler-utils) is not installed";
  const std::string info = command_output("pdfinfo -enc UTF-8 " + (dir / "alt.pdf").string());
  EXPECT_NE(info.find("Title:           " + std::string(kAlt) + "\n"), std::string::npos) << info;
  EXPECT_NE(info.find("Subject:         " + kDescription + "\n"), std::string::npos) << info;
}

TEST(AltText, AFigureWithoutItHasNone) {
  const fs::path dir = scratch("alt-none");
  const fs::path scene = dir / "plain.yaml";
  std::ofstream(scene) << "figure: {size: [200, 150], dpi: 100}\ndraw:\n  - point: [0, 0, 0]\n";
  ASSERT_EQ(geofig("render " + scene.string() + " --format png,svg -o " + dir.string()).status, 0);
  EXPECT_TRUE(itxt(dir / "plain.png").empty());
  EXPECT_EQ(bytes(dir / "plain.svg").find("<title>"), std::string::npos);
}

TEST(AltText, LintAltNamesTheFiguresWithout) {
  const fs::path dir = scratch("alt-lint");
  alt_scene(dir);
  const fs::path plain = dir / "plain.yaml", panels = dir / "panels.yaml";
  std::ofstream(plain) << "draw:\n  - point: [0, 0, 0]\n";
  // Every panel with its own alt: the figure is described.
  std::ofstream(panels) << "panels:\n  - {alt: 'A point.', draw: [{point: [0, 0, 0]}]}\n  - {alt: 'Another.', draw: [{point: [1, 0, 0]}]}\n";
  Outcome o = geofig("lint --alt " + dir.string());
  EXPECT_EQ(o.status, 1);
  EXPECT_NE(o.out.find(plain.string() + ": warning: the figure has no alt text: give figure: {alt: …}"), std::string::npos) << o.out;
  EXPECT_EQ(o.out.find("alt.yaml"), std::string::npos) << o.out;
  EXPECT_EQ(o.out.find("panels.yaml"), std::string::npos) << o.out;
  // Without --alt lint does not ask for it.
  EXPECT_EQ(geofig("lint " + plain.string()).status, 0);
  fs::remove(plain);
  EXPECT_EQ(geofig("lint --alt " + dir.string()).status, 0);
}

}  // namespace
