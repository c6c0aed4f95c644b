// The OpenType MATH table of a math font: the TeX layout constants, italic
// corrections, top-accent attachment points and the vertical size variants
// of delimiters. All values are in font units.
#pragma once

#include <cstdint>
#include <optional>
#include <unordered_map>
#include <utility>
#include <vector>

namespace geofig::typeset {

struct MathConstants {
  int script_percent_scale_down = 70;
  int script_script_percent_scale_down = 50;
  int axis_height = 250;
  int accent_base_height = 450;
  int subscript_shift_down = 247;
  int subscript_top_max = 344;
  int subscript_baseline_drop_min = 200;
  int superscript_shift_up = 363;
  int superscript_shift_up_cramped = 289;
  int superscript_bottom_min = 108;
  int superscript_baseline_drop_max = 250;
  int sub_superscript_gap_min = 160;
  int superscript_bottom_max_with_subscript = 344;
  int space_after_script = 56;
  int fraction_numerator_shift_up = 394;
  int fraction_denominator_shift_down = 345;
  int fraction_numerator_gap_min = 40;
  int fraction_rule_thickness = 40;
  int fraction_denominator_gap_min = 40;
  int overbar_vertical_gap = 120;
  int overbar_rule_thickness = 40;
  int radical_vertical_gap = 50;
  int radical_rule_thickness = 40;
  int radical_extra_ascender = 40;
};

class MathTable {
 public:
  // Parses the table's bytes (from FT_Load_Sfnt_Table, tag 'MATH'); nullopt
  // when they are not a MATH table this reader understands.
  static std::optional<MathTable> parse(const std::vector<uint8_t>& bytes);

  const MathConstants& constants() const { return constants_; }
  int italic_correction(uint32_t glyph) const;          // 0 when none
  std::optional<int> top_accent_attachment(uint32_t glyph) const;
  // Larger versions of a glyph for growing delimiters: (glyph, height+depth), smallest first.
  const std::vector<std::pair<uint32_t, int>>* vertical_variants(uint32_t glyph) const;

 private:
  MathConstants constants_;
  std::unordered_map<uint32_t, int> italic_;
  std::unordered_map<uint32_t, int> top_accent_;
  std::unordered_map<uint32_t, std::vector<std::pair<uint32_t, int>>> vertical_;
};

}  // namespace geofig::typeset
