// The script-size glyph variants of a math font: the GSUB feature 'ssty'
// (OpenType MATH: "script style"), which replaces a glyph in a sub- or
// superscript by a variant drawn for that size — a little wider and heavier,
// as TeX's cmr7 and cmr5 are beside cmr10. Latin Modern Math has an
// alternate substitution with two alternates per glyph: the first for script
// style, the second for script-script style.
#pragma once

#include <cstdint>
#include <optional>
#include <unordered_map>
#include <vector>

namespace geofig::typeset {

class ScriptVariants {
 public:
  // Parses the bytes of a GSUB table (from FT_Load_Sfnt_Table, tag 'GSUB');
  // nullopt when it has no 'ssty' lookup this reader understands (single or
  // alternate substitution, also through extension lookups).
  static std::optional<ScriptVariants> parse(const std::vector<uint8_t>& gsub);

  // The glyph to use at script level 1 (script) or 2 (script-script); the
  // glyph itself when it has no variant. An alternate list shorter than the
  // level gives its last entry, as the OpenType feature description says.
  uint32_t at_level(uint32_t glyph, int level) const;

  size_t size() const { return alternates_.size(); }

 private:
  std::unordered_map<uint32_t, std::vector<uint32_t>> alternates_;
};

}  // namespace geofig::typeset
