// Which faces a label is set in: the catalogue behind a style's `font:` —
// the OpenType math fonts Debian packages, each with the text face of its
// family for \text words, a sans choice for slides, or a font file by path.
#pragma once

#include <filesystem>
#include <string>
#include <variant>
#include <vector>

namespace geofig::typeset {

struct FontFaces {
  std::string name;              // as the style named it: "pagella", or the path of a font file
  std::filesystem::path math;    // an OpenType math font: its MATH table sets everything in math mode
  std::filesystem::path text;    // words of \text and text outside $…$
  // Empty: every math character comes from `math`. Set (the sans choice):
  // the Latin letters of math italic come from this face and upright Latin
  // letters and digits from `text`, as beamer sets math on a slide; Greek,
  // operators and the structure (scripts, fractions, radicals) keep `math`.
  std::filesystem::path letters;
  bool operator==(const FontFaces&) const = default;
};

// The names a style's `font:` takes, the default (latin-modern) first.
const std::vector<std::string>& font_names();

// The faces of a name of font_names(), or of a path to an .otf or .ttf file
// (relative to `relative_to`, the scene's folder), which then sets math and
// \text alike. An error, in words, when the name is unknown or a file is
// missing. Files are found in GEOFIG_FONT_DIR first, then in Debian's folders.
std::variant<FontFaces, std::string> choose_font(const std::string& name_or_path, const std::filesystem::path& relative_to);

// Latin Modern Math with Latin Modern Roman, TeX's default article look;
// throws std::runtime_error when fonts-lmodern is missing.
FontFaces default_font();

}  // namespace geofig::typeset
