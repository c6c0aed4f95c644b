// Themes: one figure recoloured for where it is shown, applied to its
// DrawList after everything else, so the sheets and every item alike take it.
//   dark        a dark paper; ink (strokes, points, labels) lightened to the
//               paper's contrast: greys turn over (black ink becomes near
//               white), and any ink is mixed with white until it reads at
//               4.5:1 (WCAG AA for text) on the paper; fills keep their
//               colour; halos are the paper's.
//   print       for a grey-scale printer: all line art and labels black,
//               fills grey by their lightness within a band that neither
//               vanishes on paper nor hides the lines drawn over it.
//   colorblind  the lecture palette's colours replaced by the Okabe–Ito
//               palette's nearest by hue (told apart with any colour vision),
//               any other colour by the one nearest in hue and lightness;
//               the scene adds letters where colour alone told (frame axes).
#pragma once

#include "draw/draw_list.h"
#include "scene/figure.h"

namespace geofig::figure {

// The theme's paper for a figure on the default white; any other paper stays.
draw::Rgba themed_paper(scene::Theme theme, const draw::Rgba& paper);
// A line's, point's or label's colour in the theme, on `paper` (themed already).
draw::Rgba themed_ink(scene::Theme theme, const draw::Rgba& ink, const draw::Rgba& paper);
// A surface's fill in the theme.
draw::Rgba themed_fill(scene::Theme theme, const draw::Rgba& fill);

// WCAG 2's contrast ratio of two colours, 1 to 21 (their alpha aside).
double contrast_ratio(const draw::Rgba& a, const draw::Rgba& b);

// Recolours every colour of the list (lecture: leaves it as it is).
void apply_theme(scene::Theme theme, draw::DrawList& list);

}  // namespace geofig::figure
