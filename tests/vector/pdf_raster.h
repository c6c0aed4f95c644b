// A figure's PDF rasterised by pdftocairo, as `geofig check` rasterises it,
// or its SVG by rsvg-convert, for the tests that measure the vector pages'
// pixels against the PNG's.
#pragma once

#include <optional>

#include "draw/draw_list.h"
#include "golden/image.h"
#include "render/renderer.h"
#include "vector/vector_figure.h"

namespace geofig::vector {

// The figure's PDF or SVG (`format`) at its dpi, the PNG's size; nullopt where
// the rasterizer is missing.
// `scale` times the dpi: the page zoomed in, as a reader zooms a PDF.
std::optional<golden::Pixels> vector_raster(const draw::DrawList& list, render::Renderer& renderer, Format format,
                                            int scale = 1);

// The figure's PDF, as vector_raster rasterises it.
std::optional<golden::Pixels> pdf_raster(const draw::DrawList& list, render::Renderer& renderer);

}  // namespace geofig::vector
