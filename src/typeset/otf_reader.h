// Reading OpenType tables (MATH, GSUB): big-endian fields with bounds checks,
// so a malformed table reads as zeros instead of reading past its end, and
// the Coverage tables both use.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace geofig::typeset {

class OtfReader {
 public:
  explicit OtfReader(const std::vector<uint8_t>& b) : b_(b) {}
  uint16_t u16(size_t at) const { return at + 2 <= b_.size() ? uint16_t(b_[at] << 8 | b_[at + 1]) : 0; }
  int16_t i16(size_t at) const { return int16_t(u16(at)); }
  uint32_t u32(size_t at) const { return uint32_t(u16(at)) << 16 | u16(at + 2); }
  bool has(size_t at, size_t n) const { return at + n <= b_.size(); }

  // The glyphs of a Coverage table, in coverage-index order.
  std::vector<uint32_t> coverage(size_t at) const {
    std::vector<uint32_t> out;
    const uint16_t format = u16(at);
    if (format == 1) {
      const uint16_t n = u16(at + 2);
      for (uint16_t i = 0; i < n; ++i) out.push_back(u16(at + 4 + 2 * i));
    } else if (format == 2) {
      const uint16_t n = u16(at + 2);
      for (uint16_t i = 0; i < n; ++i) {
        const size_t r = at + 4 + 6 * size_t(i);
        const uint16_t start = u16(r), end = u16(r + 2), first_index = u16(r + 4);
        if (end < start) continue;
        if (out.size() < size_t(first_index) + (end - start + 1u)) out.resize(size_t(first_index) + (end - start + 1u));
        for (uint32_t g = start; g <= end; ++g) out[first_index + (g - start)] = g;
      }
    }
    return out;
  }

 private:
  const std::vector<uint8_t>& b_;
};

}  // namespace geofig::typeset
