// A font face loaded with FreeType, with glyph metrics in font units and
// rasterisation at any pixel size and sub-pixel offset (no hinting: the
// outlines are drawn as designed, as TeX's output is).
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "base/outline.h"
#include "typeset/font_choice.h"
#include "typeset/math_table.h"
#include "typeset/script_variants.h"

namespace geofig::typeset {

struct GlyphMetrics {
  int advance = 0;                 // font units
  int x_min = 0, x_max = 0;        // ink box, font units, y up
  int y_min = 0, y_max = 0;
};

struct GlyphBitmap {
  int left = 0, top = 0;           // pixel offset of the bitmap from the pen position (top is up)
  int width = 0, rows = 0;
  std::vector<uint8_t> coverage;
};

class Font {
 public:
  // Throws std::runtime_error naming the file when FreeType cannot open it.
  explicit Font(const std::filesystem::path& path);
  ~Font();
  Font(const Font&) = delete;
  Font& operator=(const Font&) = delete;

  int units_per_em() const { return units_per_em_; }
  // The glyph for a code point; nullopt when the font has none.
  std::optional<uint32_t> glyph(char32_t codepoint) const;
  const GlyphMetrics& metrics(uint32_t glyph) const;
  GlyphBitmap render(uint32_t glyph, double size_px, double dx, double dy) const;
  // Appends the glyph's outline as designed (unhinted, in font units scaled
  // exactly), set at `size_px` with its pen at (x, y) of a y-down frame.
  void append_outline(uint32_t glyph, double size_px, double x, double y, base::Outline& out) const;
  const MathTable* math() const { return math_ ? &*math_ : nullptr; }
  // The glyph's script-size variant at script level 1 or 2 ('ssty'); the glyph itself at level 0
  // or when the font has none.
  uint32_t script_variant(uint32_t glyph, int level) const {
    return script_variants_ ? script_variants_->at_level(glyph, level) : glyph;
  }
  const std::filesystem::path& path() const { return path_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::filesystem::path path_;
  int units_per_em_ = 1000;
  std::optional<MathTable> math_;
  std::optional<ScriptVariants> script_variants_;
  mutable std::unordered_map<uint32_t, GlyphMetrics> metrics_;
};

// The faces a label is set in (typeset/font_choice.h): `math`, an OpenType
// math font whose MATH table sets everything in math mode, `text` for words
// outside $…$ and in \text, and `letters` (null but for the sans choice) for
// the Latin letters of math italic.
struct FontSet {
  std::unique_ptr<Font> math;
  std::unique_ptr<Font> text;
  std::unique_ptr<Font> letters;
};

// Throws std::runtime_error naming the file when one cannot be opened, and
// when the math font has no MATH table (its constants, size variants and
// assemblies are what the layout is made of: a plain font cannot set math).
FontSet load_fonts(const FontFaces& faces);

}  // namespace geofig::typeset
