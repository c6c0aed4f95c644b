// A vector figure rasterized for comparison with its PNG golden: a PDF by
// poppler's pdftocairo, an SVG by librsvg's rsvg-convert (Debian's
// poppler-utils and librsvg2-bin: scripts/setup.sh test, or apt), at the figure's dpi, so one pixel
// of the raster is one pixel of the PNG. pdftocairo, not pdftoppm: poppler's
// own rasterizer snaps thin strokes to whole pixels ("stroke adjustment"),
// which no viewer of a LaTeX document does and which would hide real
// differences among its own.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "golden/image.h"
#include "scene/output_format.h"

namespace geofig::cli {

// The program that rasterizes a format ("pdftocairo", "rsvg-convert").
const char* rasterizer_of(scene::OutputFormat format);

// The page rasterized to width x height pixels (its size at its dpi, which a
// rasterizer might otherwise round up by one where the page's size in points
// is not whole); nullopt, with `error` saying why (the rasterizer missing or
// failing), when it cannot.
std::optional<golden::Pixels> rasterize_vector(const std::vector<uint8_t>& bytes, scene::OutputFormat format, int width,
                                               int height, std::string& error);

}  // namespace geofig::cli
