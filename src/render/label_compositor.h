// Labels are set on the final image on the CPU, pixel-snapped so their
// strokes stay as crisp as the typesetter made them, over a white halo that
// keeps them legible over lines. Always on top: a textbook never hides a label.
#pragma once

#include <string>
#include <vector>

#include "draw/camera.h"
#include "draw/primitives.h"
#include "render/image.h"

namespace geofig::render {

// Whether the label's bitmap at `origin` (rounded to whole pixels, as it is
// set) lies inside its panel and the image; and the warning when it does not.
bool label_fits(const draw::Viewport& viewport, int image_width, int image_height, const draw::Label& label,
                const draw::Vec2& origin);
std::string clipped_label_warning(const draw::Label& label);

// Composites one label; appends a warning when it does not fit the image.
// The label is clipped to its panel's `viewport` (and warned about when it
// does not fit). With `ids` (one per pixel), the label's object_id is
// written where its glyphs are.
void composite_label(Image& image, const draw::Viewport& viewport, const draw::Label& label,
                     const draw::Vec2& anchor_px, double px_per_pt, const draw::Rgba& paper,
                     std::vector<std::string>& warnings, std::vector<uint32_t>* ids = nullptr);

}  // namespace geofig::render
