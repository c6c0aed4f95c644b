// The labels of a figure as LaTeX source over its PDF drawn without them
// (`--format pdf_tex`), as Inkscape's PDF+LaTeX export writes: a `picture`
// whose first `\put` is the PDF and whose others set each label's TeX at the
// place geofig's placement chose, so `\input{fig.pdf_tex}` sets the labels
// in the document's own fonts and with its own macros.
#pragma once

#include <string>

#include "draw/draw_list.h"
#include "render/renderer.h"

namespace geofig::vector {

// Whether the overlay sets this label rather than the PDF: every typeset
// label (one given as coverage alone, with no TeX behind it, stays in the PDF).
bool label_set_by_latex(const draw::Label& label);

// The picture over a page (`page`: the figure's pixels the PDF shows) whose
// PDF is included as `pdf_name`; `layers`: the plan's, whose panels' views
// say where each label's anchor lands. Each label is put at its baseline, on
// the side of its formula that faces its anchor (docs/decisions.md).
std::string latex_overlay(const draw::DrawList& list, const render::SurfaceLayers& layers, const render::PixelBox& page,
                          const std::string& pdf_name);

// A label's TeX as LaTeX reads it in text mode: math throughout ($…$ around
// it) unless it has dollars of its own.
std::string label_latex(const std::string& text);

}  // namespace geofig::vector
