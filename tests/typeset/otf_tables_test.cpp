// The OpenType tables the typesetter reads (MATH, GSUB) come from a file: a
// truncated or corrupted table must read as "no data", never out of bounds.
// (The asan preset runs this under AddressSanitizer.)
#include <gtest/gtest.h>

#include <cstdint>
#include <fstream>
#include <iterator>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "typeset/math_table.h"
#include "typeset/script_variants.h"
#include "typeset/typesetter.h"

namespace geofig::typeset {
namespace {

// One table of an OpenType file, found through its table directory.
std::vector<uint8_t> table(const std::vector<uint8_t>& font, const char tag[4]) {
  auto u16 = [&](size_t at) { return uint32_t(font[at] << 8 | font[at + 1]); };
  auto u32 = [&](size_t at) { return u16(at) << 16 | u16(at + 2); };
  const uint32_t n = u16(4);
  for (uint32_t i = 0; i < n; ++i) {
    const size_t rec = 12 + 16 * size_t(i);
    if (std::string(reinterpret_cast<const char*>(&font[rec]), 4) == std::string(tag, 4)) {
      const uint32_t off = u32(rec + 8), len = u32(rec + 12);
      return std::vector<uint8_t>(font.begin() + off, font.begin() + off + len);
    }
  }
  return {};
}

std::vector<uint8_t> math_font_bytes() {
  static const Typesetter t;
  std::ifstream in(t.fonts().math->path(), std::ios::binary);
  return std::vector<uint8_t>((std::istreambuf_iterator<char>(in)), {});
}

TEST(OtfTables, TheRealTablesParse) {
  const auto font = math_font_bytes();
  const auto gsub = table(font, "GSUB"), math = table(font, "MATH");
  ASSERT_FALSE(gsub.empty());
  ASSERT_FALSE(math.empty());
  const auto v = ScriptVariants::parse(gsub);
  ASSERT_TRUE(v.has_value());
  EXPECT_GT(v->size(), 900u);  // Latin Modern Math: 995 glyphs with two script alternates
  EXPECT_TRUE(MathTable::parse(math).has_value());
}

TEST(OtfTables, TruncatedAndCorruptedTablesNeverReadOutOfBounds) {
  const auto font = math_font_bytes();
  for (const char* tag : {"GSUB", "MATH"}) {
    const auto bytes = table(font, tag);
    auto parse = [&](const std::vector<uint8_t>& b) {
      if (std::string(tag) == "GSUB") (void)ScriptVariants::parse(b);
      else (void)MathTable::parse(b);
    };
    for (size_t len : {size_t(0), size_t(1), size_t(9), size_t(64), bytes.size() / 7, bytes.size() / 2, bytes.size() - 1}) {
      parse(std::vector<uint8_t>(bytes.begin(), bytes.begin() + std::min(len, bytes.size())));
    }
    std::mt19937 rng(7);
    for (int k = 0; k < 200; ++k) {
      std::vector<uint8_t> b = bytes;
      for (int j = 0; j < 8; ++j) b[rng() % b.size()] = uint8_t(rng());
      parse(b);
    }
  }
  SUCCEED();  // reaching here (without a sanitizer report) is the test
}

}  // namespace
}  // namespace geofig::typeset
