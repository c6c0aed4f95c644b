#include "vector/latex_overlay.h"

#include <cmath>
#include <cstdio>

#include "draw/screen_ink.h"

namespace geofig::vector {

namespace {

// A number as the overlay writes it: five decimals, no "-0.00000".
std::string tex_number(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.5f", std::abs(v) < 5e-6 ? 0.0 : v);
  return b;
}

// LaTeX's \makebox(0,0)[…] alignment, horizontally, for a placement: the
// formula's end nearest its anchor stays where geofig's was, so a document
// font that sets it wider or narrower grows away from what it labels.
const char* horizontal_alignment(draw::Anchor placement) {
  switch (placement) {
    case draw::Anchor::left:
    case draw::Anchor::above_left:
    case draw::Anchor::below_left: return "[r]";
    case draw::Anchor::right:
    case draw::Anchor::above_right:
    case draw::Anchor::below_right: return "[l]";
    case draw::Anchor::center:
    case draw::Anchor::above:
    case draw::Anchor::below: return "";
  }
  return "";
}

// Where along the formula's width that alignment holds it: 0 its pen start, 1 its end.
double alignment_fraction(draw::Anchor placement) {
  const std::string a = horizontal_alignment(placement);
  return a == "[l]" ? 0.0 : a == "[r]" ? 1.0 : 0.5;
}

// xcolor's rgb of a label's colour laid over the paper at its opacity: the
// label is set over a halo of the paper, so that is what a reader sees (a
// see-through paper leaves the colour as it is).
std::string latex_color(const draw::Rgba& c, const draw::Rgba& paper) {
  const double a = paper.a > 0 ? std::clamp(double(c.a), 0.0, 1.0) : 1.0;
  const auto mix = [&](double ink, double under) { return tex_number(a * ink + (1 - a) * under); };
  return "\\color[rgb]{" + mix(c.r, paper.r) + "," + mix(c.g, paper.g) + "," + mix(c.b, paper.b) + "}";
}

}  // namespace

bool label_set_by_latex(const draw::Label& label) { return !label.bitmap.outline.empty() && !label.text.empty(); }

std::string label_latex(const std::string& text) {
  return text.find('$') == std::string::npos ? "$" + text + "$" : text;
}

std::string latex_overlay(const draw::DrawList& list, const render::SurfaceLayers& layers, const render::PixelBox& page,
                          const std::string& pdf_name) {
  const double px_per_pt = draw::points_to_pixels(1.0, list.dpi);
  const double width_bp = page.width / px_per_pt;  // the PDF's points are PostScript points: bp in TeX
  std::string out;
  out += "%% The labels of " + pdf_name + ", set by the document that includes this file (made by geofig).\n";
  out += "%% \\input{<this file>} needs \\usepackage{graphicx} and \\usepackage{xcolor}; the labels take\n";
  out += "%% the document's fonts, size and macros. \\def\\geofigwidth{8cm} before \\input scales the\n";
  out += "%% drawing (not its labels) to that width; without it the figure has its natural size.\n";
  out += "\\begingroup%\n";
  out += "  \\providecommand\\color[2][]{%\n";
  out += "    \\errmessage{(geofig) the labels' colours need xcolor: \\string\\usepackage{xcolor}}%\n";
  out += "    \\renewcommand\\color[2][]{}}%\n";
  out += "  \\ifx\\geofigwidth\\undefined%\n";
  out += "    \\setlength{\\unitlength}{" + tex_number(width_bp) + "bp}%\n";
  out += "  \\else%\n";
  out += "    \\setlength{\\unitlength}{\\geofigwidth}%\n";
  out += "  \\fi%\n";
  out += "  \\global\\let\\geofigwidth\\undefined%\n";
  // Lengths in units of the figure's width, y up from its bottom edge.
  const auto x_of = [&](double x_px) { return tex_number((x_px - page.x) / page.width); };
  const auto y_of = [&](double y_px) { return tex_number((page.y + page.height - y_px) / page.width); };
  out += "  \\begin{picture}(1," + tex_number(double(page.height) / page.width) + ")%\n";
  out += "    \\put(0,0){\\includegraphics[width=\\unitlength,page=1]{" + pdf_name + "}}%\n";
  for (size_t i = 0; i < list.panels.size(); ++i) {
    for (const draw::Label& l : list.panels[i].labels) {
      if (!label_set_by_latex(l)) continue;
      const draw::Vec2 a = draw::label_anchor_px(l, layers.panels.at(i).view);
      const draw::Vec2 o = draw::label_origin(l, a, px_per_pt);
      // The bitmap's whole-pixel corner, as the PNG and the PDF set it.
      const double x0 = std::round(o.x()), y0 = std::round(o.y());
      const double x = x0 + l.bitmap.pen_x + alignment_fraction(l.placement) * l.bitmap.advance_px;
      const double y = y0 + l.bitmap.baseline;
      // \smash: no height or depth, so the box's reference point is the baseline.
      out += "    \\put(" + x_of(x) + "," + y_of(y) + "){" + latex_color(l.color, list.background) + "\\makebox(0,0)" +
             horizontal_alignment(l.placement) + "{\\smash{" + label_latex(l.text) + "}}}%\n";
    }
  }
  out += "  \\end{picture}%\n";
  out += "\\endgroup%\n";
  return out;
}

}  // namespace geofig::vector
