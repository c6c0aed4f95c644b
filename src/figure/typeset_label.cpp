#include "figure/typeset_label.h"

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
  return out;
}

}  // namespace geofig::figure
