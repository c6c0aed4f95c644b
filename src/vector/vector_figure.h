// A DrawList as a vector PDF or SVG page, through Cairo: the same figure the
// PNG shows, with its line art as paths (each stroke split into the runs its
// surfaces hide, ink_pieces.h), its shaded surfaces as the GL renderer's
// images at the figure's dpi under the line art (render::SurfaceLayers), and
// its labels as the fonts' outlines over a halo stroked from them. The page is
// the figure's physical size (its pixels at its dpi), and the bytes depend on
// the figure alone: no dates, a fixed creator.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "draw/draw_list.h"
#include "render/renderer.h"
#include "vector/flat_fills.h"

namespace geofig::vector {

enum class Format { pdf, svg };

struct VectorResult {
  std::vector<uint8_t> bytes;
  std::vector<std::string> warnings;  // as the PNG's: a label clipped at the edge of its panel
  int width_px = 0, height_px = 0;    // the page in the figure's pixels: the PNG's size
  std::vector<std::pair<std::string, double>> timings;  // milliseconds per phase (GEOFIG_PROFILE)
};

// The page shows `page`, pixels of the image (the PNG's crop box, or the
// whole image); `fills`, per panel, the flat surfaces drawn as fills
// (flat_fills.h), placed. Throws std::runtime_error when Cairo fails.
VectorResult write_vector_figure(const draw::DrawList& list, const render::SurfaceLayers& layers, Format format,
                                 const render::PixelBox& page, const std::vector<std::vector<FlatFill>>& fills = {});

// Renders the surfaces (and, for `crop: content`, the PNG's crop box) with
// `renderer`, then writes the page.
VectorResult render_vector_figure(const draw::DrawList& list, render::Renderer& renderer, Format format);

}  // namespace geofig::vector
