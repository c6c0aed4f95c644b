// The built-in typesetter: a label string in the TeX the notes use, turned
// into a coverage bitmap with its baseline, in the TeX look, with no TeX
// installation. Fonts: Latin Modern Math and Latin Modern Roman unless the
// style chooses others (typeset/font_choice.h).
#pragma once

#include <cstdint>
#include <map>
#include <mutex>
#include <string>
#include <variant>
#include <vector>

#include "base/outline.h"
#include "typeset/font.h"
#include "typeset/layout.h"
#include "typeset/macros.h"
#include "typeset/parse.h"

namespace geofig::typeset {

struct Bitmap {
  int width = 0, height = 0;
  int baseline = 0;  // row of the baseline, from the top
  int origin_x = 0;  // column of the pen's start
  std::vector<uint8_t> coverage;  // rows top to bottom
};

struct Typeset {
  Bitmap bitmap;
  Box box;  // the layout, in pixels, y up from the baseline at origin_x
  // The same ink as the bitmap, as the fonts' outlines and the rules'
  // rectangles, in the bitmap's pixels (y down from its top-left corner):
  // what a vector back end draws instead of the coverage.
  base::Outline outline;
};

struct TypesetError {
  int column;  // 1-based, in the label
  std::string message;
};

class Typesetter {
 public:
  // Loads the default fonts; throws std::runtime_error when they are missing.
  Typesetter();
  // size_pt: the em of the label in points; dpi: of the figure; `macros`
  // (a figure style's \newcommands), when given, are expanded first;
  // `font`, when given, the faces a style chose (loaded on first use, then
  // kept: one command sets many figures in few fonts). Throws
  // std::runtime_error when a chosen font cannot be loaded.
  std::variant<Typeset, TypesetError> typeset(const std::string& label, double size_pt, double dpi,
                                              const Macros* macros = nullptr, const FontFaces* font = nullptr) const;
  // The default faces, and those of a choice.
  const FontSet& fonts() const { return fonts_; }
  const FontSet& fonts(const FontFaces& faces) const;

 private:
  FontFaces default_faces_;
  FontSet fonts_;
  mutable std::mutex chosen_mutex_;  // `serve` sets labels from more than one thread
  mutable std::map<std::string, FontSet> chosen_;  // by the faces' paths
};

// Renders a laid-out box (pixels, y up) into a bitmap with a one-pixel margin.
Bitmap rasterize(const Box& box);

// The box's glyphs and rules as outlines in the frame of `bitmap` (its rasterization).
base::Outline outline_of(const Box& box, const Bitmap& bitmap);

}  // namespace geofig::typeset
