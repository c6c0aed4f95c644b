// The plain text a typeset glyph stands for, so that a PDF or SVG that writes
// labels as text can say what each glyph means (its ToUnicode map): a reader
// searching for "x" or "b1" finds the math italic x and the b with its
// subscript one.
#pragma once

#include <cstdint>
#include <string>

#include "typeset/font.h"

namespace geofig::figure {

// The UTF-8 text of `glyph` in `font`: the character the font's character map
// gives it (a script-size variant counts as its base glyph), in its
// compatibility form (Unicode's NFKC for the mathematical alphabets: 𝑥 is
// "x", 𝐛 is "b", ℝ is "R", 𝛼 is "α"); empty for a glyph no character maps to
// (an assembly's piece) and for a combining mark (the arrow of \vec), which
// adds nothing a reader searches for.
std::string glyph_text(const typeset::Font& font, uint32_t glyph);

// The compatibility form of one character of the mathematical alphabets
// (U+1D400 to U+1D7FF, and the letter-like holes in them such as ℎ and ℝ);
// other characters as they are.
char32_t plain_letter(char32_t c);

}  // namespace geofig::figure
