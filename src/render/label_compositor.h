// Labels are set on the final image on the CPU, pixel-snapped so their
// strokes stay as crisp as the typesetter made them, over a halo that keeps
// them legible over lines: it removes the ink under the label, not the
// surfaces (a label on a tinted plane keeps the tint around its glyphs).
// Always on top: a textbook never hides a label.
#pragma once

#include <string>
#include <vector>

#include "draw/camera.h"
#include "draw/primitives.h"
#include "render/image.h"
#include "render/pixel_rect.h"

namespace geofig::render {

// Whether the label's bitmap at `origin` (rounded to whole pixels, as it is
// set) lies inside its panel and the image; and the warning when it does not.
bool label_fits(const draw::Viewport& viewport, int image_width, int image_height, const draw::Label& label,
                const draw::Vec2& origin);
std::string clipped_label_warning(const draw::Label& label);

// The pixels a label's halo can cover, its glyphs' box grown by the halo's
// width (whole pixels, as it is set at `anchor_px`), not clipped.
PixelRect label_halo_rect(const draw::Label& label, const draw::Vec2& anchor_px, double px_per_pt);

// Composites one label; appends a warning when it does not fit the image.
// The label is clipped to its panel's `viewport` (and warned about when it
// does not fit). Its halo knocks out the ink under it and nothing else: it
// takes each pixel towards `surfaces` (the figure's surfaces alone, the
// image's size), or towards the paper where none is given (a figure whose
// halos lie on paper alone). With `ids` (one per pixel), the label's
// object_id is written where its glyphs are.
void composite_label(Image& image, const draw::Viewport& viewport, const draw::Label& label,
                     const draw::Vec2& anchor_px, double px_per_pt, const draw::Rgba& paper,
                     std::vector<std::string>& warnings, std::vector<uint32_t>* ids = nullptr,
                     const Image* surfaces = nullptr);

}  // namespace geofig::render
