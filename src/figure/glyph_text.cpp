#include "figure/glyph_text.h"

#include <map>
#include <mutex>
#include <unordered_map>
#include <vector>

namespace geofig::figure {

namespace {

// The characters whose glyphs a label can use: ASCII, Latin-1, Greek, the
// general punctuation, letter-like, arrow, operator and technical blocks, and
// the mathematical alphabets. A glyph reached by no character of these is an
// assembly's piece or a variant no reader would search for.
std::vector<char32_t> candidate_characters() {
  std::vector<char32_t> out;
  const std::pair<char32_t, char32_t> blocks[] = {{0x20, 0x7E},     {0xA0, 0xFF},     {0x370, 0x3FF},
                                                  {0x2000, 0x206F}, {0x2100, 0x21FF}, {0x2200, 0x23FF},
                                                  {0x27C0, 0x27FF}, {0x2980, 0x2AFF}, {0x1D400, 0x1D7FF}};
  for (const auto& [a, b] : blocks) {
    for (char32_t c = a; c <= b; ++c) out.push_back(c);
  }
  return out;
}

// Glyph -> character, for one font: built once, from the forward map, the
// lowest character winning (the letter over a compatibility duplicate), and a
// script-size variant ('ssty') given its base glyph's character.
class ReverseMap {
 public:
  explicit ReverseMap(const typeset::Font& font) {
    for (const char32_t c : candidate_characters()) {
      const auto g = font.glyph(c);
      if (!g) continue;
      map_.emplace(*g, c);
      for (int level = 1; level <= 2; ++level) map_.emplace(font.script_variant(*g, level), c);
    }
  }
  char32_t at(uint32_t glyph) const {
    const auto it = map_.find(glyph);
    return it == map_.end() ? 0 : it->second;
  }

 private:
  std::unordered_map<uint32_t, char32_t> map_;
};

const ReverseMap& reverse_map(const typeset::Font& font) {
  static std::mutex mutex;
  static std::map<std::string, ReverseMap> maps;  // by font file: a Font lives as long as its typesetter
  const std::lock_guard<std::mutex> lock(mutex);
  const std::string key = font.path().string();
  auto it = maps.find(key);
  if (it == maps.end()) it = maps.emplace(key, ReverseMap(font)).first;
  return it->second;
}

bool combining_mark(char32_t c) { return (c >= 0x300 && c <= 0x36F) || (c >= 0x20D0 && c <= 0x20FF); }

void append_utf8(std::string& out, char32_t c) {
  if (c < 0x80) {
    out += char(c);
  } else if (c < 0x800) {
    out += char(0xC0 | (c >> 6));
    out += char(0x80 | (c & 0x3F));
  } else if (c < 0x10000) {
    out += char(0xE0 | (c >> 12));
    out += char(0x80 | ((c >> 6) & 0x3F));
    out += char(0x80 | (c & 0x3F));
  } else {
    out += char(0xF0 | (c >> 18));
    out += char(0x80 | ((c >> 12) & 0x3F));
    out += char(0x80 | ((c >> 6) & 0x3F));
    out += char(0x80 | (c & 0x3F));
  }
}

}  // namespace

char32_t plain_letter(char32_t c) {
  // Thirteen Latin alphabets of 52 letters (bold, italic, ..., monospace).
  if (c >= 0x1D400 && c < 0x1D400 + 13 * 52) {
    const int k = int(c - 0x1D400) % 52;
    return k < 26 ? char32_t('A' + k) : char32_t('a' + k - 26);
  }
  if (c == 0x1D6A4) return U'ı';
  if (c == 0x1D6A5) return U'ȷ';
  // Five Greek alphabets of 58: Α–Ω (ϴ in the place of the missing U+03A2),
  // ∇, α–ω, ∂, and the variants ϵ ϑ ϰ ϕ ϱ ϖ.
  if (c >= 0x1D6A8 && c < 0x1D6A8 + 5 * 58) {
    const int k = int(c - 0x1D6A8) % 58;
    if (k < 25) return k == 17 ? char32_t(0x3F4) : char32_t(0x391 + k);
    if (k == 25) return 0x2207;
    if (k < 51) return char32_t(0x3B1 + k - 26);
    const char32_t rest[] = {0x2202, 0x3F5, 0x3D1, 0x3F0, 0x3D5, 0x3F1, 0x3D6};
    return rest[k - 51];
  }
  if (c == 0x1D7CA) return 0x3DC;
  if (c == 0x1D7CB) return 0x3DD;
  if (c >= 0x1D7CE && c <= 0x1D7FF) return char32_t('0' + int(c - 0x1D7CE) % 10);
  // The letters of those alphabets that Unicode had before them (the holes).
  switch (c) {
    case 0x210E: return 'h';
    case 0x212C: return 'B';
    case 0x2130: return 'E';
    case 0x2131: return 'F';
    case 0x210B: return 'H';
    case 0x2110: return 'I';
    case 0x2112: return 'L';
    case 0x2133: return 'M';
    case 0x211B: return 'R';
    case 0x212F: return 'e';
    case 0x210A: return 'g';
    case 0x2134: return 'o';
    case 0x212D: return 'C';
    case 0x210C: return 'H';
    case 0x2111: return 'I';
    case 0x211C: return 'R';
    case 0x2128: return 'Z';
    case 0x2102: return 'C';
    case 0x210D: return 'H';
    case 0x2115: return 'N';
    case 0x2119: return 'P';
    case 0x211A: return 'Q';
    case 0x211D: return 'R';
    case 0x2124: return 'Z';
    default: return c;
  }
}

std::string glyph_text(const typeset::Font& font, uint32_t glyph) {
  const char32_t c = reverse_map(font).at(glyph);
  std::string out;
  if (c == 0 || combining_mark(c)) return out;
  append_utf8(out, plain_letter(c));
  return out;
}

}  // namespace geofig::figure
