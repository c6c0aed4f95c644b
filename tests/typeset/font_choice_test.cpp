// The fonts a style chooses: each named font's faces load with their MATH
// tables, labels are set with the chosen font's own metrics and constants,
// the sans choice takes its letters from the sans faces, and a font that
// cannot set math is refused with a message.
#include <gtest/gtest.h>

#include <cmath>

#include "typeset/symbols.h"
#include "typeset/typesetter.h"
#include "typeset_fixture.h"

namespace geofig::typeset {
namespace {

using namespace test;

FontFaces faces(const std::string& name) {
  auto r = choose_font(name, ".");
  EXPECT_TRUE(std::holds_alternative<FontFaces>(r)) << name << ": " << std::get<std::string>(r);
  return std::holds_alternative<FontFaces>(r) ? std::get<FontFaces>(r) : FontFaces{};
}

Box lay_in(const std::string& font, const std::string& label) {
  const FontFaces f = faces(font);
  auto r = setter().typeset(label, kPt, kDpi, nullptr, &f);
  EXPECT_TRUE(std::holds_alternative<Typeset>(r)) << label << " in " << font;
  return std::holds_alternative<Typeset>(r) ? std::get<Typeset>(r).box : Box{};
}

TEST(FontChoice, EveryNamedFontLoadsWithItsMathTable) {
  ASSERT_EQ(font_names().front(), "latin-modern");
  for (const std::string& name : font_names()) {
    const FontFaces f = faces(name);
    EXPECT_EQ(f.name, name);
    const FontSet& set = setter().fonts(f);
    ASSERT_NE(set.math->math(), nullptr) << name;
    EXPECT_GT(set.math->math()->constants().axis_height, 0) << name;
    EXPECT_TRUE(set.text->glyph(U'a')) << name << ": its text face sets \\text words";
  }
  // The default is latin-modern's faces, loaded once.
  EXPECT_EQ(&setter().fonts(faces("latin-modern")), &setter().fonts());
}

TEST(FontChoice, ALabelInPagellaIsSetWithPagellasMetrics) {
  const FontSet& pagella = setter().fonts(faces("pagella"));
  const Box lm = lay("x"), pg = lay_in("pagella", "x");
  ASSERT_EQ(pg.glyphs.size(), 1u);
  EXPECT_EQ(pg.glyphs[0].font, pagella.math.get());
  const uint32_t x = *pagella.math->glyph(U'𝑥');
  const double k = kEm / pagella.math->units_per_em();
  EXPECT_NEAR(pg.width, (pagella.math->metrics(x).advance + pagella.math->math()->italic_correction(x)) * k, 1e-9);
  EXPECT_NEAR(pg.height, pagella.math->metrics(x).y_max * k, 1e-9);
  EXPECT_GT(std::abs(pg.width - lm.width), 0.05) << "Palatino's x is wider than Latin Modern's";
}

TEST(FontChoice, ScriptsAreShiftedByTheChosenFontsConstants) {
  for (const std::string name : {"pagella", "termes", "dejavu"}) {
    const FontSet& set = setter().fonts(faces(name));
    const MathConstants& k = set.math->math()->constants();
    const Box b = lay_in(name, "b_1");
    ASSERT_EQ(b.glyphs.size(), 2u) << name;
    const double unit = kEm / set.math->units_per_em();
    // TeX's rule 18b: down by SubscriptShiftDown, or more where the script's top would stand over SubscriptTopMax.
    const double script_height = set.math->metrics(b.glyphs[1].glyph).y_max * unit * k.script_percent_scale_down / 100.0;
    const double down = std::max(k.subscript_shift_down * unit, script_height - k.subscript_top_max * unit);
    EXPECT_NEAR(b.glyphs[1].y, -down, 1e-9) << name;
    EXPECT_NEAR(b.glyphs[1].size_px, kEm * k.script_percent_scale_down / 100.0, 1e-9) << name;
    EXPECT_EQ(b.glyphs[1].font, set.math.get());
  }
}

TEST(FontChoice, TextWordsAreInTheFamilysTextFace) {
  const FontSet& set = setter().fonts(faces("termes"));
  const Box b = lay_in("termes", "\\text{at}");
  ASSERT_EQ(b.glyphs.size(), 2u);
  EXPECT_EQ(b.glyphs[0].font, set.text.get());
  EXPECT_NE(set.text->path(), set.math->path());
}

TEST(FontChoice, SansSetsLettersAndDigitsInTheSansFaces) {
  const FontSet& sans = setter().fonts(faces("sans"));
  ASSERT_NE(sans.letters, nullptr);
  const Box b = lay_in("sans", "x_1 + \\alpha \\cos\\theta");
  // x in the oblique sans, 1 and cos in the upright sans, + α θ in the math font
  std::vector<const Font*> fonts;
  for (const PlacedGlyph& g : b.glyphs) fonts.push_back(g.font);
  ASSERT_EQ(fonts.size(), 8u);
  EXPECT_EQ(fonts[0], sans.letters.get());
  EXPECT_EQ(fonts[0]->glyph(U'x'), b.glyphs[0].glyph);
  EXPECT_EQ(fonts[1], sans.text.get());
  EXPECT_EQ(fonts[2], sans.math.get());
  EXPECT_EQ(fonts[3], sans.math.get());
  for (int i = 4; i < 7; ++i) EXPECT_EQ(fonts[size_t(i)], sans.text.get()) << i;
  EXPECT_EQ(fonts[7], sans.math.get());
  // An oblique letter's overhang stands in for its italic correction: f's superscript clears its ink.
  const Box f2 = lay_in("sans", "f^2");
  const GlyphMetrics& m = sans.letters->metrics(f2.glyphs[0].glyph);
  EXPECT_GE(f2.glyphs[1].x + 1e-9, std::max(m.advance, m.x_max) * kEm / sans.letters->units_per_em());
}

TEST(FontChoice, LatinOfMathItalic) {
  EXPECT_EQ(latin_of_math_italic(U'𝑎'), U'a');
  EXPECT_EQ(latin_of_math_italic(U'𝑍'), U'Z');
  EXPECT_EQ(latin_of_math_italic(U'ℎ'), U'h');
  EXPECT_EQ(latin_of_math_italic(U'a'), 0u);
  EXPECT_EQ(latin_of_math_italic(U'𝛼'), 0u);
}

TEST(FontChoice, AnUnknownNameListsTheChoices) {
  const auto r = choose_font("palatino", ".");
  ASSERT_TRUE(std::holds_alternative<std::string>(r));
  EXPECT_EQ(std::get<std::string>(r),
            "unknown font 'palatino' (choose latin-modern, pagella, termes, bonum, schola, dejavu, sans, or give the "
            "path of an .otf or .ttf math font)");
}

TEST(FontChoice, AMissingFileIsNamed) {
  const auto r = choose_font("fonts/nowhere.otf", "/tmp");
  ASSERT_TRUE(std::holds_alternative<std::string>(r));
  EXPECT_EQ(std::get<std::string>(r), "font file /tmp/fonts/nowhere.otf not found");
}

TEST(FontChoice, AFontFileByPathSetsMathAndText) {
  const FontFaces schola = faces("schola");
  const FontFaces by_path = faces(schola.math.string());
  EXPECT_EQ(by_path.math, schola.math);
  EXPECT_EQ(by_path.text, schola.math);
  EXPECT_TRUE(by_path.letters.empty());
  EXPECT_NE(setter().fonts(by_path).math->math(), nullptr);
}

TEST(FontChoice, AFontWithoutAMathTableIsRefused) {
  // Latin Modern Roman, the default's text face, is a text font: no MATH table.
  const std::filesystem::path roman = default_font().text;
  const FontFaces f = faces(roman.string());
  try {
    (void)load_fonts(f);
    FAIL() << "a font without a MATH table was loaded";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), "font " + roman.string() +
                                         " has no MATH table, which labels are set with (its constants, size variants "
                                         "and assemblies): choose an OpenType math font, such as those `font:` names");
  }
}

}  // namespace
}  // namespace geofig::typeset
