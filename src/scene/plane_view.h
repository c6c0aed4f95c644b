// The view a panel takes when its scene gives it no camera. A figure of the
// plane — every item it draws lying in z = 0 — is seen as the plane is drawn
// on paper: orthographically, looking down −z with x to the right and y up,
// framed by what it draws (fit: content). Any other panel keeps the view of
// space, a perspective camera above and in front of the origin. A written
// camera is always kept. docs/decisions.md says why the rule is "everything
// drawn lies in z = 0" and not "written with values of the plane".
#pragma once

#include <vector>

#include "scene/figure.h"

namespace geofig::scene {

// Whether the panel draws something and everything it draws lies in the
// plane: points, ends of arrows and lines, arcs about ez, parallelograms
// spanned in xy and discs about ez, label anchors, all within a z range of
// 1 % of their width in x or y (a backdrop a hair below the ink, as Fig. 3.10
// lays its discs, is of the plane). A sphere, band, cone or mesh has depth and
// never does; nor does a panel whose drawing is a single point (nothing to frame).
bool lies_in_plane(const PanelSpec& panel);

// The default camera of space: a perspective view from (4.5, −6, 3.2) at the origin.
CameraSpec space_default_camera();

// The default camera of the plane at `dpi`: orthographic, looking down −z,
// y up, fitted to the content with the fit's default margin (2 mm).
CameraSpec plane_default_camera(double dpi);

// Every panel of `f` whose camera is a default (none written) takes the
// plane's when it lies in the plane, else keeps the one of space. Not for an
// animation (`animated`): a fitted view would move from frame to frame, so it
// keeps the view of space unless it writes a camera.
void choose_default_views(Figure& f, bool animated);

// The steps of a build share their framing (cli/build_steps.h), so a panel
// takes the plane's default in every step or in none: in every step where
// each step that draws in it lies in the plane, else the view of space in all.
void agree_default_views(std::vector<Figure>& steps);

}  // namespace geofig::scene
