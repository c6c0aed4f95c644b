// Labels written as text in an SVG (--vector-labels text). Cairo's SVG surface
// draws glyphs as <symbol> paths, each glyph once and <use>d where it is set,
// with no characters: a browser cannot find or copy them. So the words of
// each label are added as an invisible <text> over its glyphs (as an OCR
// layer over a scan), its baseline and width the label's, so find-in-page
// and selection land on the label.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace geofig::vector {

// One label's words and where they lie, in the SVG's units (points, y down).
struct LabelWords {
  std::string text;            // UTF-8
  double x = 0, baseline = 0;  // the pen's start
  double width = 0;            // the formula's advance
  double size = 0;             // its em
};

// The SVG with a <g> of the labels' words as its last child; unchanged when there are none.
std::vector<uint8_t> with_svg_label_words(const std::vector<uint8_t>& svg, const std::vector<LabelWords>& words);

}  // namespace geofig::vector
