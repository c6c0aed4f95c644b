#include "typeset/typesetter.h"

#include <algorithm>
#include <cmath>
#include <map>

namespace geofig::typeset {

Typesetter::Typesetter() : default_faces_(default_font()), fonts_(load_fonts(default_faces_)) {}

const FontSet& Typesetter::fonts(const FontFaces& faces) const {
  if (faces.math == default_faces_.math && faces.text == default_faces_.text && faces.letters == default_faces_.letters) {
    return fonts_;
  }
  const std::string key = faces.math.string() + "\n" + faces.text.string() + "\n" + faces.letters.string();
  const std::lock_guard<std::mutex> lock(chosen_mutex_);
  auto it = chosen_.find(key);
  if (it == chosen_.end()) it = chosen_.emplace(key, load_fonts(faces)).first;
  return it->second;
}

std::variant<Typeset, TypesetError> Typesetter::typeset(const std::string& label, double size_pt, double dpi,
                                                        const Macros* macros, const FontFaces* font) const {
  auto parsed = parse_expanded(label, macros);
  if (auto* e = std::get_if<ParseError>(&parsed)) return TypesetError{e->column, e->message};
  const Node& root = std::get<Node>(parsed);
  Layout layout(font ? fonts(*font) : fonts_, size_pt * dpi / 72.0);
  int column = 0;
  if (char32_t missing = layout.missing_glyph(root, &column)) {
    char hex[16];
    std::snprintf(hex, sizeof hex, "U+%04X", unsigned(missing));
    return TypesetError{column, std::string("the fonts have no glyph for ") + hex};
  }
  Typeset out;
  out.box = layout.lay_out(root);
  out.bitmap = rasterize(out.box);
  out.outline = outline_of(out.box, out.bitmap);
  return out;
}

base::Outline outline_of(const Box& box, const Bitmap& b) {
  base::Outline out;
  for (const PlacedGlyph& g : box.glyphs) g.font->append_outline(g.glyph, g.size_px, b.origin_x + g.x, b.baseline - g.y, out);
  for (const Rule& r : box.rules) out.rectangle(b.origin_x + r.x, b.baseline - (r.y + r.height), r.width, r.height);
  return out;
}

Bitmap rasterize(const Box& box) {
  struct Piece {
    GlyphBitmap bitmap;
    int x0, y0;  // top-left, in a y-down frame whose origin is the pen start on the baseline
    int assembly;
  };
  std::vector<Piece> pieces;
  // The box may have negative width (\!, a negative space) or height: the
  // bitmap covers the pen start and the box's extent either way.
  int min_x = std::min(0, int(std::floor(box.width))), max_x = std::max(0, int(std::ceil(box.width)));
  int min_y = std::min(int(std::floor(-box.height)), int(std::ceil(box.depth)));
  int max_y = std::max(int(std::floor(-box.height)), int(std::ceil(box.depth)));
  for (const PlacedGlyph& g : box.glyphs) {
    // Integer pixel plus a sub-pixel shift of the outline, y down.
    const double px = g.x, py = -g.y;
    const int ix = int(std::floor(px)), iy = int(std::floor(py));
    Piece p{g.font->render(g.glyph, g.size_px, px - ix, -(py - iy)), 0, 0, g.assembly};
    p.x0 = ix + p.bitmap.left;
    p.y0 = iy - p.bitmap.top;
    min_x = std::min(min_x, p.x0);
    min_y = std::min(min_y, p.y0);
    max_x = std::max(max_x, p.x0 + p.bitmap.width);
    max_y = std::max(max_y, p.y0 + p.bitmap.rows);
    pieces.push_back(std::move(p));
  }
  for (const Rule& r : box.rules) {
    min_x = std::min(min_x, int(std::floor(r.x)));
    max_x = std::max(max_x, int(std::ceil(r.x + r.width)));
    min_y = std::min(min_y, int(std::floor(-(r.y + r.height))));
    max_y = std::max(max_y, int(std::ceil(-r.y)));
  }
  const int margin = 1;
  Bitmap b;
  b.width = max_x - min_x + 2 * margin;
  b.height = max_y - min_y + 2 * margin;
  b.origin_x = margin - min_x;
  b.baseline = margin - min_y;
  std::vector<float> acc(size_t(b.width) * size_t(b.height), 0.0f);
  // The parts of a glyph assembly overlap by design: within one, a pixel
  // takes the most any part covers it (their union, where the parts' edges
  // agree), so the overlaps of an arrow's shaft are not drawn twice as dark.
  std::map<int, std::vector<float>> assemblies;
  for (const Piece& p : pieces) {
    std::vector<float>& into = p.assembly ? assemblies.try_emplace(p.assembly, acc.size(), 0.0f).first->second : acc;
    for (int y = 0; y < p.bitmap.rows; ++y) {
      for (int x = 0; x < p.bitmap.width; ++x) {
        const int bx = p.x0 + x + b.origin_x, by = p.y0 + y + b.baseline;
        float& a = into[size_t(by) * size_t(b.width) + size_t(bx)];
        const float c = p.bitmap.coverage[size_t(y) * size_t(p.bitmap.width) + size_t(x)] / 255.0f;
        a = p.assembly ? std::max(a, c) : a + c;
      }
    }
  }
  for (const auto& [id, union_of_parts] : assemblies) {
    for (size_t i = 0; i < acc.size(); ++i) acc[i] += union_of_parts[i];
  }
  // Rules (fraction bars, radical overbars) with exact coverage at their edges.
  for (const Rule& r : box.rules) {
    const double x0 = r.x + b.origin_x, x1 = x0 + r.width;
    const double y0 = b.baseline - (r.y + r.height), y1 = b.baseline - r.y;
    for (int y = int(std::floor(y0)); y < int(std::ceil(y1)); ++y) {
      const double cy = std::min(y1, y + 1.0) - std::max(y0, double(y));
      for (int x = int(std::floor(x0)); x < int(std::ceil(x1)); ++x) {
        const double cx = std::min(x1, x + 1.0) - std::max(x0, double(x));
        acc[size_t(y) * size_t(b.width) + size_t(x)] += float(std::max(0.0, cx) * std::max(0.0, cy));
      }
    }
  }
  b.coverage.resize(acc.size());
  for (size_t i = 0; i < acc.size(); ++i) b.coverage[i] = uint8_t(std::lround(std::min(1.0f, acc[i]) * 255.0f));
  return b;
}

}  // namespace geofig::typeset
