#include "typeset/script_variants.h"

#include <algorithm>

#include "typeset/otf_reader.h"

namespace geofig::typeset {

namespace {

constexpr uint16_t kSingle = 1, kAlternate = 3, kExtension = 7;

// One subtable of an ssty lookup (its real type, after any extension).
void read_subtable(const OtfReader& r, size_t at, uint16_t type, std::unordered_map<uint32_t, std::vector<uint32_t>>& out) {
  const uint16_t format = r.u16(at);
  const std::vector<uint32_t> covered = r.coverage(at + r.u16(at + 2));
  if (type == kSingle && format == 1) {
    const uint16_t delta = r.u16(at + 4);
    for (uint32_t g : covered) out.emplace(g, std::vector<uint32_t>{uint32_t(uint16_t(g + delta))});
  } else if (type == kSingle && format == 2) {
    const uint16_t n = r.u16(at + 4);
    for (size_t i = 0; i < covered.size() && i < n; ++i) out.emplace(covered[i], std::vector<uint32_t>{r.u16(at + 6 + 2 * i)});
  } else if (type == kAlternate && format == 1) {
    const uint16_t n = r.u16(at + 4);
    for (size_t i = 0; i < covered.size() && i < n; ++i) {
      const size_t set = at + r.u16(at + 6 + 2 * i);
      const uint16_t count = r.u16(set);
      if (!r.spend(1u + count)) return;
      std::vector<uint32_t> alts;
      for (uint16_t k = 0; k < count && r.has(set + 2 + 2 * k, 2); ++k) alts.push_back(r.u16(set + 2 + 2 * k));
      if (!alts.empty()) out.emplace(covered[i], std::move(alts));
    }
  }
}

}  // namespace

std::optional<ScriptVariants> ScriptVariants::parse(const std::vector<uint8_t>& gsub) {
  const OtfReader r(gsub);
  if (!r.has(0, 10) || r.u16(0) != 1) return std::nullopt;
  const size_t features = r.u16(6), lookups = r.u16(8);
  ScriptVariants v;
  const uint16_t feature_count = r.u16(features);
  for (uint16_t f = 0; f < feature_count && !r.exhausted(); ++f) {
    const size_t record = features + 2 + 6 * size_t(f);
    if (!r.has(record, 6) || !r.spend(1)) break;
    if (!(gsub[record] == 's' && gsub[record + 1] == 's' && gsub[record + 2] == 't' && gsub[record + 3] == 'y')) continue;
    const size_t feature = features + r.u16(record + 4);
    const uint16_t lookup_count = r.u16(feature + 2);
    for (uint16_t l = 0; l < lookup_count && r.spend(1); ++l) {
      const size_t lookup = lookups + r.u16(lookups + 2 + 2 * size_t(r.u16(feature + 4 + 2 * l)));
      const uint16_t type = r.u16(lookup), subtables = r.u16(lookup + 4);
      for (uint16_t s = 0; s < subtables && r.spend(1); ++s) {
        size_t sub = lookup + r.u16(lookup + 6 + 2 * s);
        uint16_t real = type;
        if (type == kExtension) {  // format 1: the real type and a 32-bit offset from the extension
          real = r.u16(sub + 2);
          sub += r.u32(sub + 4);
        }
        read_subtable(r, sub, real, v.alternates_);
      }
    }
  }
  if (v.alternates_.empty() || r.exhausted()) return std::nullopt;
  return v;
}

uint32_t ScriptVariants::at_level(uint32_t glyph, int level) const {
  if (level <= 0) return glyph;
  const auto it = alternates_.find(glyph);
  if (it == alternates_.end()) return glyph;
  return it->second[size_t(std::min<int>(level, int(it->second.size())) - 1)];
}

}  // namespace geofig::typeset
