// An evaluated scene (scene::Figure) as a DrawList: marks become primitives
// (analytic surfaces and arcs stay analytic: draw tessellates them for the
// view), labels are typeset, meshes are loaded, cameras asked to fit are
// framed; then each panel is seen once (draw/seen_figure.h) and its labels
// placed against that view. Label and mesh errors come back as SceneErrors at
// the position of their text in the scene file.
#pragma once

#include <vector>

#include "draw/draw_list.h"
#include "draw/seen_figure.h"
#include "scene/figure.h"
#include "typeset/typesetter.h"

namespace geofig::figure {

// The figure as every back end and lint draw it: one view per panel.
draw::SeenFigure see_scene_figure(const scene::Figure& figure, const typeset::Typesetter& typesetter);

// The steps of a build (figure: {steps: N}), each evaluated at its step, as
// one figure each: a panel asked to fit its content is fitted once over what
// every step draws, so each step shows the same framing; labels are placed
// per step. Every step is one figure of the same scene (same panels, size).
std::vector<draw::SeenFigure> see_scene_steps(const std::vector<scene::Figure>& steps,
                                              const typeset::Typesetter& typesetter);

// Its DrawList alone (labels placed), for what needs no view: dumps, tests.
draw::DrawList figure_to_drawlist(const scene::Figure& figure, const typeset::Typesetter& typesetter);

}  // namespace geofig::figure
