#include "figure/typeset_label.h"

#include "figure/glyph_text.h"

namespace geofig::figure {

using namespace geofig::draw;  // this module builds DrawLists: their types unqualified

std::variant<LabelBitmap, typeset::TypesetError> typeset_label(const typeset::Typesetter& t, const std::string& text,
                                                               double size_pt, double dpi,
                                                               const typeset::Macros* macros,
                                                               const typeset::FontFaces* font) {
  auto r = t.typeset(text, size_pt, dpi, macros, font);
  if (auto* e = std::get_if<typeset::TypesetError>(&r)) return *e;
  auto& set = std::get<typeset::Typeset>(r);
  auto& b = set.bitmap;
  LabelBitmap out;
  out.width = b.width;
  out.height = b.height;
  out.baseline = b.baseline;
  out.coverage = std::move(b.coverage);
  out.outline = std::move(set.outline);
  out.pen_x = b.origin_x;
  out.advance_px = set.box.width;
  typeset::Box rules_only;
  rules_only.rules = set.box.rules;
  out.rules = typeset::outline_of(rules_only, b);
  for (const typeset::PlacedGlyph& g : set.box.glyphs) {
    out.glyphs.push_back({g.font->path().string(), 0, g.glyph, g.size_px, b.origin_x + g.x, b.baseline - g.y,
                          glyph_text(*g.font, g.glyph)});
  }
  return out;
}

}  // namespace geofig::figure
