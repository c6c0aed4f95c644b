#include "typeset/font.h"

#include <ft2build.h>
#include FT_FREETYPE_H
#include FT_OUTLINE_H
#include FT_TRUETYPE_TABLES_H

#include <cmath>
#include <stdexcept>

namespace geofig::typeset {

namespace {

// The bytes of one table of the font file; nullopt when it has none.
std::optional<std::vector<uint8_t>> sfnt_table(FT_Face face, FT_ULong tag) {
  FT_ULong length = 0;
  if (FT_Load_Sfnt_Table(face, tag, 0, nullptr, &length) != 0 || length == 0) return std::nullopt;
  std::vector<uint8_t> bytes(length);
  if (FT_Load_Sfnt_Table(face, tag, 0, bytes.data(), &length) != 0) return std::nullopt;
  return bytes;
}

}  // namespace

struct Font::Impl {
  FT_Library library = nullptr;
  FT_Face face = nullptr;
  ~Impl() {
    if (face) FT_Done_Face(face);
    if (library) FT_Done_FreeType(library);
  }
};

Font::Font(const std::filesystem::path& path) : impl_(std::make_unique<Impl>()), path_(path) {
  if (FT_Init_FreeType(&impl_->library)) throw std::runtime_error("FreeType failed to start");
  if (FT_New_Face(impl_->library, path.c_str(), 0, &impl_->face)) {
    throw std::runtime_error("cannot open font " + path.string());
  }
  units_per_em_ = impl_->face->units_per_EM;
  if (const auto bytes = sfnt_table(impl_->face, FT_MAKE_TAG('M', 'A', 'T', 'H'))) math_ = MathTable::parse(*bytes);
  if (math_) {
    if (const auto bytes = sfnt_table(impl_->face, FT_MAKE_TAG('G', 'S', 'U', 'B'))) script_variants_ = ScriptVariants::parse(*bytes);
  }
}

Font::~Font() = default;

std::optional<uint32_t> Font::glyph(char32_t codepoint) const {
  const FT_UInt g = FT_Get_Char_Index(impl_->face, FT_ULong(codepoint));
  if (g == 0) return std::nullopt;
  return uint32_t(g);
}

const GlyphMetrics& Font::metrics(uint32_t glyph) const {
  auto it = metrics_.find(glyph);
  if (it != metrics_.end()) return it->second;
  GlyphMetrics m;
  if (FT_Load_Glyph(impl_->face, glyph, FT_LOAD_NO_SCALE) == 0) {
    const FT_GlyphSlot s = impl_->face->glyph;
    m.advance = int(s->metrics.horiAdvance);
    m.x_min = int(s->metrics.horiBearingX);
    m.x_max = int(s->metrics.horiBearingX + s->metrics.width);
    m.y_max = int(s->metrics.horiBearingY);
    m.y_min = int(s->metrics.horiBearingY - s->metrics.height);
  }
  return metrics_.emplace(glyph, m).first->second;
}

namespace {

// FT_Outline_Decompose's callbacks: font units (y up) into the y-down frame
// of the caller, quadratic segments raised to cubics (exactly).
struct OutlineSink {
  base::Outline& out;
  double scale, x, y;
  bool open = false;
  double last_x = 0, last_y = 0;  // the current point, in the caller's frame
  void point(const FT_Vector* v, double& px, double& py) const {
    px = x + scale * double(v->x);
    py = y - scale * double(v->y);
  }
};

int sink_move(const FT_Vector* to, void* user) {
  auto& s = *static_cast<OutlineSink*>(user);
  if (s.open) s.out.close();
  s.point(to, s.last_x, s.last_y);
  s.out.move_to(s.last_x, s.last_y);
  s.open = true;
  return 0;
}
int sink_line(const FT_Vector* to, void* user) {
  auto& s = *static_cast<OutlineSink*>(user);
  s.point(to, s.last_x, s.last_y);
  s.out.line_to(s.last_x, s.last_y);
  return 0;
}
int sink_conic(const FT_Vector* control, const FT_Vector* to, void* user) {
  auto& s = *static_cast<OutlineSink*>(user);
  double qx, qy, ex, ey;
  s.point(control, qx, qy);
  s.point(to, ex, ey);
  s.out.cubic_to(s.last_x + 2.0 / 3.0 * (qx - s.last_x), s.last_y + 2.0 / 3.0 * (qy - s.last_y),
                 ex + 2.0 / 3.0 * (qx - ex), ey + 2.0 / 3.0 * (qy - ey), ex, ey);
  s.last_x = ex;
  s.last_y = ey;
  return 0;
}
int sink_cubic(const FT_Vector* c1, const FT_Vector* c2, const FT_Vector* to, void* user) {
  auto& s = *static_cast<OutlineSink*>(user);
  double ax, ay, bx, by;
  s.point(c1, ax, ay);
  s.point(c2, bx, by);
  s.point(to, s.last_x, s.last_y);
  s.out.cubic_to(ax, ay, bx, by, s.last_x, s.last_y);
  return 0;
}

}  // namespace

void Font::append_outline(uint32_t glyph, double size_px, double x, double y, base::Outline& out) const {
  FT_Face face = impl_->face;
  if (FT_Load_Glyph(face, glyph, FT_LOAD_NO_SCALE | FT_LOAD_NO_HINTING | FT_LOAD_NO_BITMAP)) return;
  if (face->glyph->format != FT_GLYPH_FORMAT_OUTLINE) return;
  OutlineSink sink{out, size_px / double(units_per_em_), x, y};
  const FT_Outline_Funcs funcs{sink_move, sink_line, sink_conic, sink_cubic, 0, 0};
  FT_Outline_Decompose(&face->glyph->outline, &funcs, &sink);
  if (sink.open) out.close();
}

GlyphBitmap Font::render(uint32_t glyph, double size_px, double dx, double dy) const {
  GlyphBitmap out;
  FT_Face face = impl_->face;
  if (FT_Set_Char_Size(face, 0, FT_F26Dot6(std::lround(size_px * 64.0)), 72, 72)) return out;
  if (FT_Load_Glyph(face, glyph, FT_LOAD_NO_HINTING | FT_LOAD_NO_BITMAP)) return out;
  FT_Outline_Translate(&face->glyph->outline, FT_Pos(std::lround(dx * 64.0)), FT_Pos(std::lround(dy * 64.0)));
  if (FT_Render_Glyph(face->glyph, FT_RENDER_MODE_NORMAL)) return out;
  const FT_Bitmap& b = face->glyph->bitmap;
  out.left = face->glyph->bitmap_left;
  out.top = face->glyph->bitmap_top;
  out.width = int(b.width);
  out.rows = int(b.rows);
  out.coverage.resize(size_t(out.width) * size_t(out.rows));
  for (int y = 0; y < out.rows; ++y) {
    for (int x = 0; x < out.width; ++x) out.coverage[size_t(y) * size_t(out.width) + size_t(x)] = b.buffer[y * b.pitch + x];
  }
  return out;
}

FontSet load_fonts(const FontFaces& faces) {
  FontSet fs;
  fs.math = std::make_unique<Font>(faces.math);
  if (!fs.math->math()) {
    throw std::runtime_error("font " + faces.math.string() +
                             " has no MATH table, which labels are set with (its constants, size variants and "
                             "assemblies): choose an OpenType math font, such as those `font:` names");
  }
  fs.text = std::make_unique<Font>(faces.text);
  if (!faces.letters.empty()) fs.letters = std::make_unique<Font>(faces.letters);
  return fs;
}

}  // namespace geofig::typeset
