#include "figure/primitive_sheet_labels.h"

#include <stdexcept>

#include "draw/primitive_sheet.h"
#include "figure/typeset_label.h"

namespace geofig::figure {

draw::DrawList typeset_primitive_sheet(const typeset::Typesetter& t, const typeset::FontFaces* font) {
  draw::DrawList list = draw::primitive_sheet();
  for (draw::Panel& p : list.panels) {
    for (draw::Label& l : p.labels) {
      auto set = typeset_label(t, l.text, draw::kPrimitiveSheetLabelPt, list.dpi, nullptr, font);
      if (auto* e = std::get_if<typeset::TypesetError>(&set)) {
        throw std::runtime_error("primitive sheet label '" + l.text + "': " + e->message);
      }
      l.bitmap = std::get<draw::LabelBitmap>(std::move(set));
    }
  }
  return list;
}

}  // namespace geofig::figure
