// A DrawList as a vector PDF or SVG page, through Cairo: the same figure the
// PNG shows, with its line art as paths (each stroke split into the runs its
// surfaces hide, ink_pieces.h), its shaded surfaces as the GL renderer's
// images at the figure's dpi under the line art (render::SurfaceLayers), and
// its labels as the fonts' outlines over a halo stroked from them. The page is
// the figure's physical size (its pixels at its dpi), and the bytes depend on
// the figure alone: no dates, a fixed creator.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "draw/draw_list.h"
#include "draw/seen_figure.h"
#include "render/renderer.h"
#include "vector/cone_arrows.h"
#include "vector/flat_fills.h"
#include "vector/ink_pieces.h"

namespace geofig::vector {

// pdf_tex: the PDF without its typeset labels, and beside it the LaTeX that
// sets them (latex_overlay.h).
enum class Format { pdf, svg, pdf_tex };

// How a PDF or SVG draws its labels' glyphs: as the fonts' outlines (paths:
// exact in every viewer, nothing to embed), or as text in an embedded subset
// of the fonts, with each glyph's characters (searchable, copyable, read
// aloud); the same glyphs at the same places either way.
enum class LabelGlyphs { outlines, text };

struct VectorOptions {
  LabelGlyphs glyphs = LabelGlyphs::outlines;
  std::string pdf_name = "figure.pdf";  // pdf_tex: the name the overlay includes the PDF by
};

struct VectorResult {
  std::vector<uint8_t> bytes;
  std::string latex_overlay;          // pdf_tex: the .pdf_tex file's text
  std::vector<std::string> warnings;  // as the PNG's: a label clipped at the edge of its panel
  int width_px = 0, height_px = 0;    // the page in the figure's pixels: the PNG's size
  std::vector<std::pair<std::string, double>> timings;  // milliseconds per phase (GEOFIG_PROFILE)
};

// What every vector format of one figure draws, computed once for all of
// them: the page (pixels of the image: the PNG's crop box, or the whole
// image), the surfaces and depth from one set of GL passes
// (render::SurfaceLayers), the flat fills (flat_fills.h) placed, and each
// panel's ink cut into the runs its surfaces hide (ink_pieces.h), and the
// opaque cone arrows as shaded shapes (cone_arrows.h).
struct VectorPlan {
  render::PixelBox page;
  render::SurfaceLayers layers;
  std::vector<std::vector<FlatFill>> fills;
  std::vector<std::vector<Piece>> pieces;
  std::vector<std::vector<ConeArrowShape>> cone_arrows;  // per panel, as shapes (cone_arrows.h); none: in the images
  std::vector<std::pair<std::string, double>> timings;
};

// `page`: the PNG's crop box when the figure was rasterised already
// (RenderResult::crop); without it, a figure with `crop: content` is
// rasterised once here to find it. Throws as the renderer does.
VectorPlan plan_vector_figure(const draw::SeenFigure& figure, render::Renderer& renderer,
                              std::optional<render::PixelBox> page = std::nullopt);

// The page in one format. Throws std::runtime_error when Cairo fails.
VectorResult write_vector_figure(const draw::SeenFigure& figure, const VectorPlan& plan, Format format,
                                 const VectorOptions& options = {});

// Frames as the pages of one PDF (animate --format pdf, for LaTeX's
// \animategraphics, which shows page after page of one file): each page drawn
// as write_vector_figure draws a figure, at that figure's size; the metadata
// (alt text) is the first frame's. Throws std::runtime_error when Cairo fails.
class PdfPages {
 public:
  PdfPages();
  ~PdfPages();
  PdfPages(const PdfPages&) = delete;
  PdfPages& operator=(const PdfPages&) = delete;
  // Adds the figure as the next page; returns its warnings (a label clipped at its panel's edge).
  // `page`: the pixels it shows, as plan_vector_figure takes them (the steps of a build share one).
  std::vector<std::string> add(const draw::SeenFigure& figure, render::Renderer& renderer,
                               std::optional<render::PixelBox> page = std::nullopt,
                               LabelGlyphs glyphs = LabelGlyphs::outlines);
  int pages() const;
  // The file's bytes; no page can be added after.
  std::vector<uint8_t> finish();

 private:
  struct State;
  std::unique_ptr<State> state_;
};

// Why a figure cannot be written as PDF or SVG (over kMaxVectorPixels), in
// words that name the limit; nullopt when it can.
std::optional<std::string> check_vector_limits(const draw::DrawList& list);

// The figure in each of `formats`, from one plan.
std::vector<VectorResult> render_vector_figures(const draw::SeenFigure& figure, render::Renderer& renderer,
                                                const std::vector<Format>& formats,
                                                std::optional<render::PixelBox> page = std::nullopt,
                                                const VectorOptions& options = {});
VectorResult render_vector_figure(const draw::SeenFigure& figure, render::Renderer& renderer, Format format,
                                  const VectorOptions& options = {});
// The list seen first (sheets, tests).
VectorResult render_vector_figure(const draw::DrawList& list, render::Renderer& renderer, Format format,
                                  const VectorOptions& options = {});

}  // namespace geofig::vector
