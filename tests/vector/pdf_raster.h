// A figure's PDF rasterised by pdftocairo, as `geofig check` rasterises it,
// for the tests that measure the PDF's pixels against the PNG's.
#pragma once

#include <optional>

#include "draw/draw_list.h"
#include "golden/image.h"
#include "render/renderer.h"

namespace geofig::vector {

// The figure's PDF at its dpi, the PNG's size; nullopt where pdftocairo is missing.
std::optional<golden::Pixels> pdf_raster(const draw::DrawList& list, render::Renderer& renderer);

}  // namespace geofig::vector
