// Framing a panel by what it draws (a scene's camera: {fit: content}): the
// camera keeps its direction, up and field of view, and gets the target and
// the distance (or, orthographic, the view height) that show everything the
// panel draws, labels included, as large as the panel allows with a margin
// on every side, centred on the axis with room to spare.
#pragma once

#include "draw/draw_list.h"

namespace geofig::draw {

// Pixels kept free at each edge of the panel.
struct FitMargins {
  double left = 0, right = 0, top = 0, bottom = 0;
};

// What the panel draws as points with the pixels their ink reaches round them
// on screen: a stroke's half width, a head's half width, a label's box at its
// preferred side. Pixel tags (in_pixels labels) are not content: they stay.
struct ContentMark {
  Vec3 at;
  double left = 0, right = 0, up = 0, down = 0;  // pixels from the point's projection
};
std::vector<ContentMark> panel_content(const Panel& panel, double px_per_pt);

// Sets panel.camera to frame the marks within the margins. False, and the
// camera unchanged, when they cannot be framed: nothing drawn, all of it at
// one point, or a label too large for the panel.
bool fit_camera(Camera& camera, const Viewport& viewport, const std::vector<ContentMark>& marks,
                const FitMargins& margins);

// The two together, the top margin raised below the panel's tag (a label in
// pixels at its top-left corner), so the content does not run under it.
bool fit_panel_to_content(Panel& panel, double px_per_pt, double margin_px);

// One camera for the same panel in every step of a build: fitted to what all
// of them draw together, so the framing does not move from step to step; each
// panel gets it (the first one's camera, tag and viewport stand for all).
bool fit_panels_to_content(const std::vector<Panel*>& steps, double px_per_pt, double margin_px);

}  // namespace geofig::draw
