#include "typeset/font_choice.h"

#include <cstdlib>
#include <stdexcept>

namespace geofig::typeset {

namespace {

// One named choice: its files and the Debian packages that hold them.
struct Family {
  const char* name;
  const char* math;     // the math font (has a MATH table)
  const char* text;     // the upright text face of the family
  const char* letters;  // "" or the face of math-italic Latin letters (sans)
  const char* packages; // what to install when a file is missing
};

// TeX Gyre's math fonts pair with the TeX Gyre text fonts they were drawn
// for (Pagella: Palatino; Termes: Times; Bonum: Bookman; Schola: Century
// Schoolbook); DejaVu Math TeX Gyre pairs with DejaVu Serif. The sans choice
// is beamer's default slide math: Latin Modern Sans letters (oblique for
// variables, upright for digits and words) over Latin Modern Math's symbols
// and structure (docs/decisions.md says why).
constexpr Family kFamilies[] = {
    {"latin-modern", "latinmodern-math.otf", "lmroman10-regular.otf", "", "fonts-lmodern"},
    {"pagella", "texgyrepagella-math.otf", "texgyrepagella-regular.otf", "", "fonts-texgyre-math and fonts-texgyre"},
    {"termes", "texgyretermes-math.otf", "texgyretermes-regular.otf", "", "fonts-texgyre-math and fonts-texgyre"},
    {"bonum", "texgyrebonum-math.otf", "texgyrebonum-regular.otf", "", "fonts-texgyre-math and fonts-texgyre"},
    {"schola", "texgyreschola-math.otf", "texgyreschola-regular.otf", "", "fonts-texgyre-math and fonts-texgyre"},
    {"dejavu", "texgyredejavu-math.otf", "DejaVuSerif.ttf", "", "fonts-texgyre-math and fonts-dejavu-core"},
    {"sans", "latinmodern-math.otf", "lmsans10-regular.otf", "lmsans10-oblique.otf", "fonts-lmodern"},
};

std::vector<std::filesystem::path> font_dirs() {
  std::vector<std::filesystem::path> dirs;
  if (const char* d = std::getenv("GEOFIG_FONT_DIR")) dirs.emplace_back(d);
  for (const char* d : {"/usr/share/texmf/fonts/opentype/public/lm-math", "/usr/share/texmf/fonts/opentype/public/lm",
                        "/usr/share/fonts/opentype/lmodern", "/usr/share/texmf/fonts/opentype/public/tex-gyre-math",
                        "/usr/share/texmf/fonts/opentype/public/tex-gyre", "/usr/share/fonts/opentype/texgyre",
                        "/usr/share/fonts/truetype/dejavu"}) {
    dirs.emplace_back(d);
  }
  return dirs;
}

// The file in the font folders, or an error naming it and its package.
std::variant<std::filesystem::path, std::string> find_font_file(const Family& f, const char* file) {
  for (const auto& d : font_dirs()) {
    if (std::filesystem::exists(d / file)) return d / file;
  }
  return std::string("font ") + f.name + " needs " + file + ", which is not installed (install Debian's " +
         f.packages + ", or set GEOFIG_FONT_DIR to a folder holding it)";
}

std::variant<FontFaces, std::string> family_faces(const Family& f) {
  FontFaces out;
  out.name = f.name;
  std::string error;
  const auto take = [&](const char* file, std::filesystem::path& into) {
    if (!*file || !error.empty()) return;
    auto p = find_font_file(f, file);
    if (auto* e = std::get_if<std::string>(&p)) error = *e;
    else into = std::get<std::filesystem::path>(p);
  };
  take(f.math, out.math);
  take(f.text, out.text);
  take(f.letters, out.letters);
  if (!error.empty()) return error;
  return out;
}

bool is_font_file(const std::string& s) {
  const std::string ext = std::filesystem::path(s).extension().string();
  return ext == ".otf" || ext == ".ttf" || ext == ".OTF" || ext == ".TTF";
}

}  // namespace

const std::vector<std::string>& font_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const Family& f : kFamilies) n.emplace_back(f.name);
    return n;
  }();
  return names;
}

std::variant<FontFaces, std::string> choose_font(const std::string& name_or_path, const std::filesystem::path& relative_to) {
  for (const Family& f : kFamilies) {
    if (name_or_path == f.name) return family_faces(f);
  }
  if (is_font_file(name_or_path)) {
    std::filesystem::path p(name_or_path);
    if (p.is_relative()) p = relative_to / p;
    if (!std::filesystem::is_regular_file(p)) return "font file " + p.string() + " not found";
    return FontFaces{name_or_path, p, p, {}};
  }
  std::string names;
  for (const std::string& n : font_names()) names += (names.empty() ? "" : ", ") + n;
  return "unknown font '" + name_or_path + "' (choose " + names + ", or give the path of an .otf or .ttf math font)";
}

FontFaces default_font() {
  auto r = family_faces(kFamilies[0]);
  if (auto* e = std::get_if<std::string>(&r)) throw std::runtime_error(*e);
  return std::get<FontFaces>(std::move(r));
}

}  // namespace geofig::typeset
