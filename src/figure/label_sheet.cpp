#include "figure/label_sheet.h"

#include <stdexcept>

#include "figure/typeset_label.h"

namespace geofig::figure {

using namespace geofig::draw;  // this module builds DrawLists: their types unqualified

const std::vector<std::string>& label_sheet_strings() {
  static const std::vector<std::string> s = {
      // the catalogue's labels
      "u", "v", "z", "x", "y", "0", "1", "-1", "a", "b", "a+b", "ab", "o", "o'", "\\vec{x}", "\\vec{y}",
      "\\vec{x}\\oplus\\vec{y}", "\\vec{b}_1", "\\vec{b}_2", "\\vec{b}_3", "x_1\\vec{b}_1", "x_2\\vec{b}_2",
      "\\vec{b}'_1", "\\vec{b}'_2", "\\vec{x}'", "A_{(o,x)}", "A_{(o,y)}", "p", "q", "x'", "y'", "t",
      "\\vec{u}", "\\vec{v}", "\\vec{w}", "\\varphi", "\\oplus", "\\boxplus", "\\#", "\\vec{o}'", "\\beta",
      "\\beta'", "\\vec{o}", "V", "O", "O'", "X", "Y", "a_{11}", "a_{21}", "r", "\\sigma", "P", "P'", "P''",
      "\\vec{o}'_r", "\\vec{o}'_\\sigma", "\\theta", "\\vec{x}_\\parallel", "\\vec{x}_\\perp", "\\vec{v}\\times\\vec{x}",
      "\\pi", "-\\pi", "m", "\\beta^*", "\\vec{x}_\\beta", "b_1", "b^*_1", "\\vec{b}^*_3",
      // constructs
      "\\alpha\\beta\\gamma\\delta\\epsilon\\varepsilon\\zeta\\eta\\vartheta\\lambda\\mu\\xi\\rho\\tau\\phi\\chi\\psi\\omega",
      "\\Gamma\\Delta\\Theta\\Lambda\\Xi\\Pi\\Sigma\\Phi\\Psi\\Omega",
      "\\mathbb{R}^3 \\mathbb{P}^2 \\mathbb{Z} \\mathbb{Q}", "\\mathbf{R}^\\top\\mathbf{R} = \\mathbf{I}",
      "\\mathcal{A} \\mathrm{rank}", "x^{y^{z}}_{i_j}", "\\hat{q} \\bar{x} \\tilde{y} \\dot{p}",
      "a \\times b \\cdot c \\ominus d \\boxminus e \\odot f \\circ g", "P \\vee Q, \\; k \\wedge l",
      "x \\in V \\mapsto y, \\; m \\to n", "\\left( \\frac{a}{b} \\right) [x] \\{y\\} |z| \\|w\\|",
      "\\sqrt{x^2+y^2} \\quad \\cos\\theta = \\frac{1}{2}(\\mathrm{tr}\\,\\mathbf{R} - 1)",
      "the dual basis $\\beta^* = [\\vec{b}^*_1, \\vec{b}^*_2, \\vec{b}^*_3]$",
      "$[\\theta, \\vec{v}]$ and $q = [\\cos\\frac{\\theta}{2}, \\vec{v}\\sin\\frac{\\theta}{2}]$",
  };
  return s;
}

DrawList label_sheet(const typeset::Typesetter& t, const typeset::FontFaces* font) {
  DrawList list;
  list.dpi = 300;
  list.width_px = 2400;
  const auto& strings = label_sheet_strings();
  const int columns = 6, short_count = 70;  // the catalogue's labels in a grid, then constructs one per row
  const int cell_w = list.width_px / columns, row_h = 110;
  const int grid_rows = (short_count + columns - 1) / columns;
  list.height_px = 60 + grid_rows * row_h + int(strings.size() - short_count) * row_h + 40;
  Camera cam;
  cam.projection = Projection::orthographic;
  cam.eye = Vec3(0, 0, 1);
  cam.up = Vec3(0, 1, 0);
  Panel p = full_image_panel(list, cam);
  for (size_t i = 0; i < strings.size(); ++i) {
    auto r = typeset_label(t, strings[i], 12, list.dpi, nullptr, font);
    if (auto* e = std::get_if<typeset::TypesetError>(&r)) {
      throw std::runtime_error("label sheet: \"" + strings[i] + "\" column " + std::to_string(e->column) + ": " + e->message);
    }
    Label l;
    l.text = strings[i];
    l.in_pixels = true;
    l.placement = Anchor::right;
    l.offset_pt = 0;
    l.halo_pt = 0;
    l.bitmap = std::get<LabelBitmap>(std::move(r));
    const int row = int(i) < short_count ? int(i) / columns : grid_rows + int(i) - short_count;
    const int col = int(i) < short_count ? int(i) % columns : 0;
    l.anchor = Vec3(60 + col * cell_w, 60 + row * row_h + row_h / 2, 0);
    p.labels.push_back(std::move(l));
  }
  list.panels.push_back(std::move(p));
  return list;
}

}  // namespace geofig::figure
