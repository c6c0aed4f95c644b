// The OpenType MATH table of a math font: the TeX layout constants, italic
// corrections, top-accent attachment points, the vertical size variants of
// delimiters and the horizontal ones (with their assemblies) of wide accents
// and arrows. All values are in font units.
#pragma once

#include <cstdint>
#include <optional>
#include <unordered_map>
#include <utility>
#include <vector>

namespace geofig::typeset {

// Every value comes from the font's MathConstants subtable (MathTable::parse
// refuses a table without one): none is Latin Modern's or any other font's.
struct MathConstants {
  int script_percent_scale_down = 0;
  int script_script_percent_scale_down = 0;
  int axis_height = 0;
  int accent_base_height = 0;
  int subscript_shift_down = 0;
  int subscript_top_max = 0;
  int subscript_baseline_drop_min = 0;
  int superscript_shift_up = 0;
  int superscript_shift_up_cramped = 0;
  int superscript_bottom_min = 0;
  int superscript_baseline_drop_max = 0;
  int sub_superscript_gap_min = 0;
  int superscript_bottom_max_with_subscript = 0;
  int space_after_script = 0;
  int fraction_numerator_shift_up = 0;
  int fraction_numerator_display_style_shift_up = 0;
  int fraction_denominator_shift_down = 0;
  int fraction_denominator_display_style_shift_down = 0;
  int fraction_numerator_gap_min = 0;
  int fraction_num_display_style_gap_min = 0;
  int fraction_rule_thickness = 0;
  int fraction_denominator_gap_min = 0;
  int fraction_denom_display_style_gap_min = 0;
  int overbar_vertical_gap = 0;
  int overbar_rule_thickness = 0;
  int overbar_extra_ascender = 0;
  int radical_vertical_gap = 0;
  int radical_display_style_vertical_gap = 0;
  int radical_rule_thickness = 0;
  int radical_extra_ascender = 0;
  int radical_kern_before_degree = 0;
  int radical_kern_after_degree = 0;
  int radical_degree_bottom_raise_percent = 0;
};

// One piece of a glyph assembly (OpenType GlyphPart): an extender may be
// repeated; neighbours overlap by up to their connector lengths.
struct GlyphPart {
  uint32_t glyph = 0;
  int start_connector = 0, end_connector = 0, full_advance = 0;
  bool extender = false;
};

// A glyph's larger versions in one direction: ready-made variants (glyph,
// advance), smallest first, and the assembly that builds any larger size.
struct GlyphConstruction {
  std::vector<std::pair<uint32_t, int>> variants;
  std::vector<GlyphPart> assembly;  // empty when the font has none
};

class MathTable {
 public:
  // Parses the table's bytes (from FT_Load_Sfnt_Table, tag 'MATH'); nullopt
  // when they are not a MATH table this reader understands, or it has no
  // MathConstants (without them nothing can be placed).
  static std::optional<MathTable> parse(const std::vector<uint8_t>& bytes);

  const MathConstants& constants() const { return constants_; }
  int italic_correction(uint32_t glyph) const;          // 0 when none
  std::optional<int> top_accent_attachment(uint32_t glyph) const;
  // Larger versions of a glyph for growing delimiters: (glyph, height+depth), smallest first.
  const std::vector<std::pair<uint32_t, int>>* vertical_variants(uint32_t glyph) const;
  // Wider versions of a glyph (accents, arrows); null when it has none.
  const GlyphConstruction* horizontal(uint32_t glyph) const;
  // MinConnectorOverlap: how far the parts of an assembly overlap at least.
  int min_connector_overlap() const { return min_connector_overlap_; }

 private:
  MathConstants constants_;
  std::unordered_map<uint32_t, int> italic_;
  std::unordered_map<uint32_t, int> top_accent_;
  std::unordered_map<uint32_t, std::vector<std::pair<uint32_t, int>>> vertical_;
  std::unordered_map<uint32_t, GlyphConstruction> horizontal_;
  int min_connector_overlap_ = 0;
};

}  // namespace geofig::typeset
