#include "typeset/math_table.h"

#include "typeset/otf_reader.h"

namespace geofig::typeset {

namespace {

// A MathValueRecord list: glyph -> value, read from a coverage offset, a count
// and records of 4 bytes (value, device offset) that follow.
void read_glyph_values(const OtfReader& r, size_t table, std::unordered_map<uint32_t, int>& out) {
  const size_t coverage = table + r.u16(table);
  const uint16_t n = r.u16(table + 2);
  const auto glyphs = r.coverage(coverage);
  if (!r.spend(n)) return;
  for (uint16_t i = 0; i < n && i < glyphs.size(); ++i) out[glyphs[i]] = r.i16(table + 4 + 4 * size_t(i));
}

// A MathGlyphConstruction: its variant records, then the GlyphAssembly its
// first offset points at (an italic correction record, a part count, parts
// of 10 bytes). False when the budget ran out.
bool read_construction(const OtfReader& r, size_t at, GlyphConstruction& out) {
  const uint16_t variants = r.u16(at + 2);
  if (!r.has(at + 4, 4 * size_t(variants)) || !r.spend(1u + variants)) return false;
  for (uint16_t j = 0; j < variants; ++j) out.variants.emplace_back(r.u16(at + 4 + 4 * size_t(j)), r.u16(at + 6 + 4 * size_t(j)));
  if (const uint16_t assembly = r.u16(at)) {
    const size_t a = at + assembly;
    const uint16_t parts = r.u16(a + 4);
    if (!r.has(a + 6, 10 * size_t(parts)) || !r.spend(1u + parts)) return false;
    for (uint16_t j = 0; j < parts; ++j) {
      const size_t p = a + 6 + 10 * size_t(j);
      out.assembly.push_back(GlyphPart{r.u16(p), r.u16(p + 2), r.u16(p + 4), r.u16(p + 6), (r.u16(p + 8) & 1) != 0});
    }
  }
  return true;
}

}  // namespace

std::optional<MathTable> MathTable::parse(const std::vector<uint8_t>& bytes) {
  OtfReader r(bytes);
  if (!r.has(0, 10) || r.u16(0) != 1) return std::nullopt;
  MathTable t;
  const size_t c = r.u16(4);
  if (!c || !r.has(c, 214)) return std::nullopt;
  {
    auto v = [&](int index) { return int(r.i16(c + 8 + 4 * size_t(index))); };  // the index-th MathValueRecord
    MathConstants& k = t.constants_;
    k.script_percent_scale_down = r.i16(c);
    k.script_script_percent_scale_down = r.i16(c + 2);
    k.axis_height = v(1);
    k.accent_base_height = v(2);
    k.subscript_shift_down = v(4);
    k.subscript_top_max = v(5);
    k.subscript_baseline_drop_min = v(6);
    k.superscript_shift_up = v(7);
    k.superscript_shift_up_cramped = v(8);
    k.superscript_bottom_min = v(9);
    k.superscript_baseline_drop_max = v(10);
    k.sub_superscript_gap_min = v(11);
    k.superscript_bottom_max_with_subscript = v(12);
    k.space_after_script = v(13);
    k.fraction_numerator_shift_up = v(28);
    k.fraction_numerator_display_style_shift_up = v(29);
    k.fraction_denominator_shift_down = v(30);
    k.fraction_denominator_display_style_shift_down = v(31);
    k.fraction_numerator_gap_min = v(32);
    k.fraction_num_display_style_gap_min = v(33);
    k.fraction_rule_thickness = v(34);
    k.fraction_denominator_gap_min = v(35);
    k.fraction_denom_display_style_gap_min = v(36);
    k.overbar_vertical_gap = v(39);
    k.overbar_rule_thickness = v(40);
    k.overbar_extra_ascender = v(41);
    k.radical_vertical_gap = v(45);
    k.radical_display_style_vertical_gap = v(46);
    k.radical_rule_thickness = v(47);
    k.radical_extra_ascender = v(48);
    k.radical_kern_before_degree = v(49);
    k.radical_kern_after_degree = v(50);
    k.radical_degree_bottom_raise_percent = r.i16(c + 8 + 4 * 51);  // a plain int16 after the records
  }
  if (const size_t gi = r.u16(6)) {
    if (const size_t italics = r.u16(gi)) read_glyph_values(r, gi + italics, t.italic_);
    if (const size_t accents = r.u16(gi + 2)) read_glyph_values(r, gi + accents, t.top_accent_);
  }
  if (const size_t mv = r.u16(8)) {
    t.min_connector_overlap_ = r.u16(mv);
    const size_t vert_coverage = mv + r.u16(mv + 2);
    const uint16_t vert_count = r.u16(mv + 6);
    const uint16_t horiz_count = r.u16(mv + 8);
    const auto glyphs = r.coverage(vert_coverage);
    for (uint16_t i = 0; i < vert_count && i < glyphs.size(); ++i) {
      const size_t construction = mv + r.u16(mv + 10 + 2 * size_t(i));
      const uint16_t variants = r.u16(construction + 2);
      if (!r.has(construction + 4, 4 * size_t(variants)) || !r.spend(1u + variants)) break;
      auto& list = t.vertical_[glyphs[i]];
      for (uint16_t j = 0; j < variants; ++j) {
        const size_t rec = construction + 4 + 4 * size_t(j);
        list.emplace_back(r.u16(rec), r.u16(rec + 2));
      }
    }
    if (r.u16(mv + 4)) {
      const auto wide = r.coverage(mv + r.u16(mv + 4));
      for (uint16_t i = 0; i < horiz_count && i < wide.size(); ++i) {
        const size_t construction = mv + r.u16(mv + 10 + 2 * (size_t(vert_count) + i));
        if (!read_construction(r, construction, t.horizontal_[wide[i]])) break;
      }
    }
  }
  if (r.exhausted()) return std::nullopt;
  return t;
}

int MathTable::italic_correction(uint32_t glyph) const {
  auto it = italic_.find(glyph);
  return it == italic_.end() ? 0 : it->second;
}

std::optional<int> MathTable::top_accent_attachment(uint32_t glyph) const {
  auto it = top_accent_.find(glyph);
  if (it == top_accent_.end()) return std::nullopt;
  return it->second;
}

const std::vector<std::pair<uint32_t, int>>* MathTable::vertical_variants(uint32_t glyph) const {
  auto it = vertical_.find(glyph);
  return it == vertical_.end() ? nullptr : &it->second;
}

const GlyphConstruction* MathTable::horizontal(uint32_t glyph) const {
  auto it = horizontal_.find(glyph);
  return it == horizontal_.end() ? nullptr : &it->second;
}

}  // namespace geofig::typeset
