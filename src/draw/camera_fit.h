// Framing a panel by what it draws (a scene's camera: {fit: content}): the
// camera keeps its direction, up and field of view, and gets the target and
// the distance (or, orthographic, the view height) that show everything the
// panel draws, labels included, as large as the panel allows with a margin
// on every side, centred on the axis with room to spare.
#pragma once

#include <optional>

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
  const Label* label = nullptr;                  // the label whose box it is, if any (into the panel)
};
std::vector<ContentMark> panel_content(const Panel& panel, double px_per_pt);

// The smallest scale (world units per pixel at the fitted target) at which
// the marks fit within the margins; none when they cannot be framed: nothing
// drawn, all of it at one point, or labels too large for the panel (one wider
// than it, or two reaching out on opposite sides farther than it is wide).
std::optional<double> fit_scale(const Camera& camera, const Viewport& viewport, const std::vector<ContentMark>& marks,
                                const FitMargins& margins);

// Sets the camera to frame the marks within the margins, as large as they fit
// or, given a scale, at that scale (panels compared side by side). False, and
// the camera unchanged, when they cannot be framed (at that scale).
bool fit_camera(Camera& camera, const Viewport& viewport, const std::vector<ContentMark>& marks,
                const FitMargins& margins, std::optional<double> scale = std::nullopt);

// The margins of a panel: `margin_px` at every edge, the top one raised below
// the panel's tag (a label in pixels at its top-left corner), so the content
// does not run under it.
FitMargins panel_margins(const Panel& panel, double px_per_pt, double margin_px);

// The two together, the top margin raised below the panel's tag (a label in
// pixels at its top-left corner), so the content does not run under it.
bool fit_panel_to_content(Panel& panel, double px_per_pt, double margin_px);

// One camera for the same panel in every step of a build: fitted to what all
// of them draw together, so the framing does not move from step to step; each
// panel gets it (the first one's camera, tag and viewport stand for all).
bool fit_panels_to_content(const std::vector<Panel*>& steps, double px_per_pt, double margin_px);

}  // namespace geofig::draw
