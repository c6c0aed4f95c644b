// Reading OpenType tables (MATH, GSUB): big-endian fields with bounds checks,
// so a malformed table reads as zeros instead of reading past its end, and
// the Coverage tables both use. A table's offsets may all point at the same
// bytes, so its counts multiply: every element read is paid from a budget in
// proportion to the table's size, and a reader whose budget ran out
// (exhausted()) is reading a malformed table — fuzz_otf found one that
// took minutes.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace geofig::typeset {

class OtfReader {
 public:
  explicit OtfReader(const std::vector<uint8_t>& b) : b_(b), budget_(16 * b.size() + 65536) {}
  uint16_t u16(size_t at) const { return at + 2 <= b_.size() ? uint16_t(b_[at] << 8 | b_[at + 1]) : 0; }
  int16_t i16(size_t at) const { return int16_t(u16(at)); }
  uint32_t u32(size_t at) const { return uint32_t(u16(at)) << 16 | u16(at + 2); }
  bool has(size_t at, size_t n) const { return at + n <= b_.size(); }

  // Pays for n elements; false (and exhausted from then on) when the budget cannot.
  bool spend(size_t n) const {
    if (n > budget_) budget_ = 0;
    else budget_ -= n;
    return budget_ > 0;
  }
  bool exhausted() const { return budget_ == 0; }

  // The glyphs of a Coverage table, in coverage-index order (at most 65536:
  // glyph ids are 16-bit; a coverage that claims more is malformed).
  std::vector<uint32_t> coverage(size_t at) const {
    std::vector<uint32_t> out;
    const uint16_t format = u16(at);
    const uint16_t n = u16(at + 2);
    if (format == 1) {
      if (!has(at + 4, 2 * size_t(n)) || !spend(n)) return {};
      for (uint16_t i = 0; i < n; ++i) out.push_back(u16(at + 4 + 2 * i));
    } else if (format == 2) {
      if (!has(at + 4, 6 * size_t(n))) return {};
      for (uint16_t i = 0; i < n; ++i) {
        const size_t r = at + 4 + 6 * size_t(i);
        const uint16_t start = u16(r), end = u16(r + 2), first_index = u16(r + 4);
        if (end < start) continue;
        const size_t size = size_t(first_index) + (end - start + 1u);
        if (size > 65536 || !spend(end - start + 1u)) return {};
        if (out.size() < size) out.resize(size);
        for (uint32_t g = start; g <= end; ++g) out[first_index + (g - start)] = g;
      }
    }
    return out;
  }

 private:
  const std::vector<uint8_t>& b_;
  mutable size_t budget_;
};

}  // namespace geofig::typeset
