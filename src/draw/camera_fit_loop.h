// Framing and placement solved together (camera: {fit: content}): the fit
// holds every label at the side placement gives it. Fitted at their preferred
// sides, placed off the ink, fitted again at the sides they took, placed
// again from their preferred sides, until the camera stays where it is (a
// fixed point) or, after a few rounds, once more at every side they took.
// Deterministic. A label that no framing shows whole (wider than the panel,
// or reaching out so far on one side that it and the rest cannot share the
// panel) is left out of the fit, so the drawing is never cut for it, and the
// figure says so, naming the label and what would fit.
//
// Panels that are compared share one scale: each is fitted alone, and all of
// them then take the smallest of their sizes (the largest world units per
// pixel), each centred in its panel.
#pragma once

#include <optional>
#include <vector>

#include "draw/seen_figure.h"

namespace geofig::draw {

// Which panels take one scale: each its own, the panels of its row that ask
// for a row's scale, or all the panels of the figure that ask for the figure's.
enum class FitShare { none, row, figure };

struct PanelFit {
  double margin_px = 0;  // kept free at each edge (and below the tag)
  FitShare share = FitShare::none;
  int row = 0;           // the panel's row in the figure's grid
};

// The steps of a figure (one DrawList each, the same panels: a build's steps,
// or one) seen, their labels placed, and the panels with a fit (fits[i] for
// panel i) framed by what all the steps draw, one camera for all of them.
std::vector<SeenFigure> fit_and_place(std::vector<DrawList> steps, const std::vector<std::optional<PanelFit>>& fits);

}  // namespace geofig::draw
