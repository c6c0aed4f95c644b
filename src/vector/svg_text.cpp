#include "vector/svg_text.h"

#include <algorithm>
#include <cstdio>
#include <stdexcept>

#include "vector/svg_alt.h"

namespace geofig::vector {

namespace {

// An SVG coordinate or size, to a thousandth of a pixel.
std::string svg_number(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.3f", v);
  return b;
}

}  // namespace

std::vector<uint8_t> with_svg_label_words(const std::vector<uint8_t>& svg, const std::vector<LabelWords>& words) {
  if (words.empty()) return svg;
  const std::string close = "</svg>";
  const auto end = std::find_end(svg.begin(), svg.end(), close.begin(), close.end());
  // Cairo always closes its root element; a document without it is a bug here, not bad input.
  if (end == svg.end()) throw std::runtime_error("the SVG has no root element to add its labels' words to");
  // fill-opacity 0: found, selected and copied, never seen (the glyphs are the <use>s under it).
  std::string layer = "<g style=\"fill:#000000;fill-opacity:0;stroke:none;font-family:serif\">\n";
  for (const LabelWords& w : words) {
    if (w.text.empty()) continue;
    layer += "<text x=\"" + svg_number(w.x) + "\" y=\"" + svg_number(w.baseline) + "\" font-size=\"" + svg_number(w.size) + "\"";
    if (w.width > 0) layer += " textLength=\"" + svg_number(w.width) + "\" lengthAdjust=\"spacingAndGlyphs\"";
    layer += ">" + xml_escaped(w.text) + "</text>\n";
  }
  layer += "</g>\n";
  std::vector<uint8_t> out(svg.begin(), end);
  out.insert(out.end(), layer.begin(), layer.end());
  out.insert(out.end(), end, svg.end());
  return out;
}

}  // namespace geofig::vector
