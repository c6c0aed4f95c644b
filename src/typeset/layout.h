// Lays out a parsed label the way TeX lays out inline math: atoms spaced by
// their classes, sub- and superscripts placed by the font's MATH constants
// and scaled to its script sizes, accents on their bases' attachment points.
// Lengths are in pixels at the label's size, y up from the baseline.
#pragma once

#include <cstdint>
#include <vector>

#include "typeset/ast.h"
#include "typeset/font.h"

namespace geofig::typeset {

struct PlacedGlyph {
  const Font* font;
  uint32_t glyph;
  double size_px;  // the em at which this glyph is set
  double x, y;     // pen position
  int assembly = 0;  // >0: a part of that glyph assembly, drawn as one shape with the others (no doubled ink where parts overlap)
};

struct Rule {
  double x, y, width, height;  // y is the bottom edge
};

struct Box {
  double width = 0, height = 0, depth = 0;
  double italic = 0;               // italic correction of a single-glyph box
  double accent_x = -1;            // top-accent attachment of a single-glyph box (<0: none)
  std::vector<PlacedGlyph> glyphs;
  std::vector<Rule> rules;
  void append(const Box& b, double dx, double dy);
};

// TeX's styles, larger first (cramped is a separate flag).
enum class Style { display, text, script, script_script };

class Layout {
 public:
  Layout(const FontSet& fonts, double size_px) : fonts_(fonts), size_px_(size_px) {}
  // Precondition: the tree came from parse_label (every symbol has a glyph
  // or was reported missing by missing_glyph()).
  Box lay_out(const Node& root);
  // The first code point the fonts cannot set, with its column; 0 when none.
  char32_t missing_glyph(const Node& root, int* column) const;

 private:
  double em(Style s) const;
  double font_units(int v, Style s) const;  // math-font units at a style's size
  // The face a symbol is set in and its character there.
  struct Face {
    const Font* font;
    char32_t codepoint;
    bool math;  // the math font: its italic corrections, accent points and script variants apply
  };
  Face face_of(const Node& n) const;
  Box symbol(const Node& n, Style s) const;
  Box list(const std::vector<Node>& kids, Style s, bool cramped, AtomClass* first = nullptr, AtomClass* last = nullptr);
  Box node(const Node& n, Style s, bool cramped, AtomClass& klass);
  Box scripts(const Node& n, Style s, bool cramped);
  Box accent(const Node& n, Style s, bool cramped);
  Box accent_mark(const Node& n, const Box& body, Style s) const;
  Box wide_glyph(uint32_t glyph, AccentWidth width, double target, Style s) const;
  Box overline(const Node& n, Style s);
  Box fraction(const Node& n, Style s, bool cramped);
  Box radical(const Node& n, Style s, bool cramped);
  Box delimited(const Node& n, Style s, bool cramped);
  Box matrix(const Node& n, Style s, bool cramped);
  Box delimiter_glyph(char32_t cp, double target, Style s) const;
  uint32_t vertical_variant(uint32_t glyph, double target, Style s) const;
  Box glyph_box(const Font& f, uint32_t g, Style s, bool math_font) const;

  const FontSet& fonts_;
  double size_px_;
  mutable int assemblies_ = 0;  // numbers each glyph assembly of the label
};

}  // namespace geofig::typeset
