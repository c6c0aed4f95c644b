#include "vector/label_fonts.h"

#include <cairo-ft.h>
#include <ft2build.h>
#include FT_FREETYPE_H

#include <map>
#include <mutex>
#include <stdexcept>

namespace geofig::vector {

cairo_font_face_t* label_font_face(const std::string& font_file, int face_index) {
  static std::mutex mutex;
  static FT_Library library = nullptr;  // outlives every face: Cairo may release one late
  static std::map<std::pair<std::string, int>, cairo_font_face_t*> faces;
  const std::lock_guard<std::mutex> lock(mutex);
  if (const auto it = faces.find({font_file, face_index}); it != faces.end()) return it->second;
  if (!library && FT_Init_FreeType(&library)) throw std::runtime_error("FreeType cannot start");
  FT_Face face = nullptr;
  if (FT_New_Face(library, font_file.c_str(), face_index, &face)) {
    throw std::runtime_error("cannot open the label font " + font_file);
  }
  cairo_font_face_t* cf = cairo_ft_font_face_create_for_ft_face(face, FT_LOAD_NO_HINTING);
  static const cairo_user_data_key_t key{};
  if (cairo_font_face_status(cf) != CAIRO_STATUS_SUCCESS ||
      cairo_font_face_set_user_data(cf, &key, face, [](void* f) { FT_Done_Face(static_cast<FT_Face>(f)); }) !=
          CAIRO_STATUS_SUCCESS) {
    cairo_font_face_destroy(cf);
    FT_Done_Face(face);
    throw std::runtime_error("cairo cannot use the label font " + font_file);
  }
  faces.emplace(std::pair{font_file, face_index}, cf);
  return cf;
}

}  // namespace geofig::vector
