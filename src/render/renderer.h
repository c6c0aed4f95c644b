// The Renderer: reads a DrawList and nothing else, and returns an image.
//
// Passes for each panel, into a target supersampled by `supersample` in each
// direction:
//   1. opaque surfaces, with depth, multisampled, then resolved;
//   2. the parts of ink hidden behind them, in each primitive's hidden style;
//   3. depth peeling, back to front, of translucent surfaces and visible ink
//      together, each layer composited over what is behind it: translucent
//      overlaps and intersections are right in any draw order, and ink behind
//      a translucent surface shows through it, dimmed;
// then (when supersampling) a box downsample in linear light, then labels on
// the CPU (pixel-exact, with halos). One context, one set of buffers reused while the size stays.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "draw/draw_list.h"
#include "draw/seen_figure.h"
#include "base/limits.h"
#include "render/canvas.h"
#include "render/context.h"
#include "render/image.h"

namespace geofig::render {

struct GpuResources;

// Anti-aliasing: opaque surfaces by multisampling (4x is the most llvmpipe
// offers for RGBA8; 1 turns it off), ink analytically at any setting, and
// everything optionally by supersampling (n x n, box-filtered in linear
// light). The defaults are the fixed setting used for tests and goldens.
struct RenderSettings {
  int msaa = 4;          // 1 or 4
  int supersample = 1;   // 1 to 4
  int max_layers = 16;   // translucent depth-peeling layers at most (a warning says when reached)
  bool object_ids = false;  // also render which object drew each pixel (for `geofig check`)
};

// Why a DrawList cannot be rendered with these settings (an absurd size, a
// sample count llvmpipe does not offer, a supersampling factor out of range),
// in words that name the limit; nullopt when it can. The scene layer turns
// this into a file:line:col message.
std::optional<std::string> check_limits(const draw::DrawList& list, const RenderSettings& settings);

struct RenderResult {
  Image image;
  std::vector<std::string> warnings;  // labels clipped at the edge, layers exhausted…
  // With RenderSettings::object_ids: per pixel (rows top down), the object_id
  // of the primitive drawn there (the front one; 0 for paper). Ink counts
  // where it covers more than half the pixel, a label where its glyphs do.
  std::vector<uint32_t> object_ids;
  // With GEOFIG_PROFILE set: milliseconds per phase (each ended by glFinish).
  std::vector<std::pair<std::string, double>> timings;
  // The pixels of the uncropped image that `image` shows: the box
  // `crop: content` cut it to, or the whole image. A vector page of the same
  // figure takes it from here, so it needs no raster pass of its own.
  PixelBox crop;
};

// How many sets of GL passes this process has run, for GEOFIG_PROFILE and for
// the test that pins them: `raster` for the PNG (a see-through paper takes
// two: on white and on black), `surfaces` for vector output's surface layers.
struct PassCounts {
  long raster = 0;
  long surfaces = 0;
};
PassCounts pass_counts();

// What the vector back end (vector/) asks of the GL renderer for one panel:
// its surfaces as images and the depth that decides which ink they hide and
// which translucent layers lie over it, exactly as the PNG's passes see them
// (the same view, depth range, multisampled resolve and depth peeling, at 1x).
struct PanelDepth {
  draw::Viewport viewport;   // of the image
  draw::ViewTransform view;  // world -> image pixels and NDC depth
  double near = 0.1, far = 100;
  bool orthographic = false;
  bool has_opaque = false;
  // Window depth per pixel of the viewport, rows top down, of the opaque
  // surfaces (1 where there is none).
  std::vector<float> opaque;
  // Where a cone head that glass cuts is decided whole (draw/whole_head.h),
  // the one depth the translucent surfaces are held against over its pixels
  // instead of `opaque` (below 1 there, 1 elsewhere); empty when none is.
  std::vector<float> decided;
  // The translucent layers as the PNG peels them, back to front: each its
  // depth (per pixel as above; where a layer has no surface it holds the
  // peel's clear value, 0, or 1 for the back faces of convex bodies) and its
  // colour alone, premultiplied, over a clear paper (the viewport's size).
  std::vector<std::vector<float>> layer_depths;
  std::vector<Image> layers;
};

// The opaque surfaces of every panel, without ink or labels, as one
// premultiplied RGBA image on a clear paper, and each panel's depth and
// translucent layers.
struct SurfaceLayers {
  Image opaque;
  std::vector<PanelDepth> panels;  // one per panel of the list
};

class Renderer {
 public:
  explicit Renderer(Backend backend, RenderSettings settings = {}, bool allow_gpu = false);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // Throws RenderError on an environment failure, and for a list that
  // check_limits refuses.
  RenderResult render(const draw::SeenFigure& figure);
  // The list seen first (for sheets and tests, which build DrawLists by hand).
  RenderResult render(const draw::DrawList& list);

  // For vector output: the surfaces and the depth of every panel, rendered
  // with these settings at 1x (supersampling does not apply). Throws as render.
  // `cone_arrows_depth_only`: the opaque cone arrows are in the depth but not
  // in the opaque image (the page paints them as shaded shapes).
  SurfaceLayers render_surface_layers(const draw::SeenFigure& figure, bool cone_arrows_depth_only = false);

  const ContextInfo& info() const { return context_->info(); }
  const RenderSettings& settings() const { return settings_; }

 private:
  RenderResult render_uncropped(const draw::SeenFigure& figure);
  RenderResult render_on_paper(const draw::SeenFigure& figure, const draw::Rgba& paper);  // an opaque paper
  // The targets made to fit and cleared to `paper` (the object ids too, with
  // `clear_ids`), with the fixed GL state every render starts from.
  void begin(const draw::DrawList& list, int supersample, const draw::Rgba& paper, bool clear_ids = true);
  // The surfaces alone under the labels' halos, at the final resolution;
  // nullopt where every halo lies on paper.
  std::optional<Image> halo_surfaces(const draw::SeenFigure& figure, const std::vector<draw::ViewTransform>& label_views,
                                     const draw::Rgba& paper);

  std::unique_ptr<GlContext> context_;       // declared first: destroyed last
  std::unique_ptr<GpuResources> resources_;  // every GL object, destroyed before the context
  RenderSettings settings_;
};

}  // namespace geofig::render
