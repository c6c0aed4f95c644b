#include "render/renderer.h"

#include <algorithm>
#include <atomic>
#include <cstdio>

#include "base/process_profile.h"
#include "draw/screen_ink.h"
#include "render/canvas.h"
#include "render/gpu_resources.h"
#include "render/label_compositor.h"
#include "render/panel_passes.h"
#include "render/panel_work.h"
#include "render/phase_timer.h"

namespace geofig::render {

std::optional<std::string> check_limits(const draw::DrawList& list, const RenderSettings& s) {
  if (s.msaa != 1 && s.msaa != 4) {
    return "multisampling " + std::to_string(s.msaa) +
           "x is not offered: llvmpipe renders RGBA8 with 4 samples at most (use 1 or 4)";
  }
  if (s.supersample < 1 || s.supersample > 4) {
    return "supersampling factor " + std::to_string(s.supersample) + " is out of range (1 to 4)";
  }
  if (list.width_px <= 0 || list.height_px <= 0) {
    return "image size " + std::to_string(list.width_px) + "x" + std::to_string(list.height_px) + " is empty";
  }
  const long long w = 1LL * list.width_px * s.supersample, h = 1LL * list.height_px * s.supersample;
  const std::string needs = "image size " + std::to_string(list.width_px) + "x" + std::to_string(list.height_px) +
                            " with supersampling " + std::to_string(s.supersample) + " needs a " + std::to_string(w) +
                            "x" + std::to_string(h) + " target, ";
  if (w > base::kMaxImageSide || h > base::kMaxImageSide) {
    return needs + "over llvmpipe's limit of " + std::to_string(base::kMaxImageSide) + " px a side";
  }
  if (w * h > base::kMaxImagePixels) {
    return needs + "over the limit of " + std::to_string(base::kMaxImagePixels) + " pixels (8192x8192)";
  }
  if (s.max_layers < 1) return "max_layers must be at least 1";
  if (!(list.dpi >= base::kMinDpi && list.dpi <= base::kMaxDpi)) {
    return "dpi " + std::to_string(list.dpi) + " is out of range (10 to 4800)";
  }
  return std::nullopt;
}

namespace {
std::atomic<long> raster_passes{0}, surface_passes{0};
}  // namespace

PassCounts pass_counts() { return {raster_passes.load(), surface_passes.load()}; }

Renderer::Renderer(Backend backend, RenderSettings settings, bool allow_gpu)
    : context_(create_context(backend, allow_gpu)), settings_(settings) {
  const base::ProfiledPhase phase("GL programs");
  resources_ = std::make_unique<GpuResources>(context_->gl());
}

Renderer::~Renderer() { resources_.reset(); }

namespace {

// The supersampled colour, box-filtered in linear light into the final
// image's target (when supersampling), bound for reading.
void downsample(GpuResources& r, int factor) {
  const GlApi& gl = r.gl;
  RenderTargets& t = r.targets;
  gl.Disable(GL_SCISSOR_TEST);
  if (factor == 1) {
    gl.BindFramebuffer(GL_FRAMEBUFFER, t.fbo_color.id());
    return;
  }
  ensure_downsampled(gl, t);
  gl.BindFramebuffer(GL_FRAMEBUFFER, t.fbo_final.id());
  gl.Viewport(0, 0, t.width, t.height);
  r.downsample.use();
  r.downsample_u.source.set(0);
  r.downsample_u.factor.set(factor);
  gl.ActiveTexture(GL_TEXTURE0);
  gl.BindTexture(GL_TEXTURE_2D, t.color.id());
  gl.BindVertexArray(r.empty_vao.id());
  gl.DrawArrays(GL_TRIANGLES, 0, 3);
}

// The bound framebuffer's pixels, rows top-down as PNG wants them (GL's are bottom-up).
Image read_image(const GlApi& gl, int width, int height) {
  Image img;
  img.width = width;
  img.height = height;
  img.rgba.resize(size_t(width) * size_t(height) * 4);
  gl.PixelStorei(GL_PACK_ALIGNMENT, 1);
  gl.ReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, img.rgba.data());
  if (const GLenum e = gl.GetError(); e != GL_NO_ERROR) {
    char code[16];
    std::snprintf(code, sizeof code, "0x%04x", e);
    throw RenderError(std::string("OpenGL error ") + code + " while rendering");
  }
  const size_t row = size_t(width) * 4;
  std::vector<uint8_t> tmp(row);
  for (int y = 0; y < height / 2; ++y) {
    uint8_t* a = &img.rgba[size_t(y) * row];
    uint8_t* b = &img.rgba[size_t(height - 1 - y) * row];
    std::copy(a, a + row, tmp.data());
    std::copy(b, b + row, a);
    std::copy(tmp.data(), tmp.data() + row, b);
  }
  return img;
}

// One id per final pixel: the supersample at the centre of its block.
std::vector<uint32_t> read_object_ids(const GlApi& gl, const RenderTargets& t) {
  const int S = t.factor, W = t.width * S, H = t.height * S;
  std::vector<uint8_t> raw(size_t(W) * size_t(H) * 4);
  gl.BindFramebuffer(GL_FRAMEBUFFER, t.fbo_ids.id());
  gl.ReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE, raw.data());
  std::vector<uint32_t> ids(size_t(t.width) * size_t(t.height), 0);
  for (int y = 0; y < t.height; ++y) {
    const int sy = H - 1 - (y * S + S / 2);
    for (int x = 0; x < t.width; ++x) {
      const uint8_t* p = &raw[(size_t(sy) * size_t(W) + size_t(x * S + S / 2)) * 4];
      ids[size_t(y) * size_t(t.width) + size_t(x)] = uint32_t(p[0]) | uint32_t(p[1]) << 8 | uint32_t(p[2]) << 16;
    }
  }
  return ids;
}

}  // namespace

RenderResult Renderer::render(const draw::DrawList& list) { return render(draw::see_figure(list)); }

RenderResult Renderer::render(const draw::SeenFigure& figure) {
  const draw::DrawList& list = figure.list;
  RenderResult result = render_uncropped(figure);
  result.crop = PixelBox{0, 0, list.width_px, list.height_px};
  if (list.crop_margin_px) {
    result.crop = content_box(result.image, list.background, *list.crop_margin_px, list.crop_keeps_width);
    result.object_ids = cropped(result.object_ids, result.image.width, result.crop);
    result.image = cropped(result.image, result.crop);
  }
  return result;
}

RenderResult Renderer::render_uncropped(const draw::SeenFigure& figure) {
  const draw::DrawList& list = figure.list;
  if (auto why = check_limits(list, settings_)) throw RenderError(*why);
  if (list.background.a >= 1) return render_on_paper(figure, list.background);
  // A see-through paper: the figure on white and on black paper gives its
  // coverage and colour (render/canvas.h), composited over the paper asked for.
  RenderResult result = render_on_paper(figure, draw::kWhite);
  const RenderResult on_black = render_on_paper(figure, draw::Rgba{0, 0, 0, 1});
  result.image = composite_over(result.image, on_black.image, list.background);
  return result;
}

void Renderer::begin(const draw::DrawList& list, int S, const draw::Rgba& paper, bool clear_ids) {
  GpuResources& r = *resources_;
  const GlApi& gl = r.gl;
  ensure_targets(gl, r.targets, list.width_px, list.height_px, S, settings_.msaa, settings_.object_ids);
  RenderTargets& t = r.targets;
  if (settings_.object_ids && clear_ids) {
    gl.BindFramebuffer(GL_FRAMEBUFFER, t.fbo_ids.id());
    gl.Disable(GL_SCISSOR_TEST);
    gl.ClearColor(0, 0, 0, 0);
    gl.Clear(GL_COLOR_BUFFER_BIT);
  }
  gl.Disable(GL_DITHER);
  gl.Disable(GL_FRAMEBUFFER_SRGB);
  gl.Disable(GL_CULL_FACE);
  gl.BindFramebuffer(GL_FRAMEBUFFER, t.fbo_opaque.id());
  gl.Viewport(0, 0, t.width * S, t.height * S);
  gl.Disable(GL_SCISSOR_TEST);
  gl.ColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  gl.DepthMask(GL_TRUE);  // whatever the last render left: the passes' depth clears need it
  gl.ClearColor(paper.r, paper.g, paper.b, paper.a);
  gl.Clear(GL_COLOR_BUFFER_BIT);
}

RenderResult Renderer::render_on_paper(const draw::SeenFigure& figure, const draw::Rgba& paper_colour) {
  ++raster_passes;
  const draw::DrawList& list = figure.list;
  const draw::Rgba paper{paper_colour.r, paper_colour.g, paper_colour.b, 1.0f};
  GpuResources& r = *resources_;
  const GlApi& gl = r.gl;
  const int S = settings_.supersample;
  RenderResult result;
  PhaseTimer timer(gl, result.timings);
  begin(list, S, paper);
  RenderTargets& t = r.targets;
  const int H = t.height * S;
  timer.mark("clear");

  const double px_per_pt_1x = draw::points_to_pixels(1.0, list.dpi);
  std::vector<draw::ViewTransform> label_views(list.panels.size());
  for (size_t i = 0; i < list.panels.size(); ++i) {
    const draw::Panel& panel = list.panels[i];
    if (panel.viewport.width <= 0 || panel.viewport.height <= 0) continue;
    const PanelWork work = prepare_panel(panel, figure.views[i], S, px_per_pt_1x);
    label_views[i] = work.view_1x;
    PanelPasses passes(r, work, panel, H, S, px_per_pt_1x, paper);
    passes.upload();
    timer.mark("prepare");
    passes.opaque(settings_.msaa);
    timer.mark("opaque");
    passes.hidden_ink();
    timer.mark("hidden ink");
    const int layers = passes.translucent(settings_.max_layers);
    timer.mark("translucent layers");
    if (layers == settings_.max_layers) {
      result.warnings.push_back("depth peeling stopped at " + std::to_string(layers) +
                                " layers; some overlapping translucent parts are missing");
    }
    passes.front_ink();
    timer.mark("front ink");
    if (settings_.object_ids) {
      passes.object_ids();
      timer.mark("object ids");
    }
    gl.Disable(GL_DEPTH_TEST);
    gl.Disable(GL_BLEND);
  }

  downsample(r, S);
  if (S > 1) timer.mark("downsample");
  result.image = read_image(gl, t.width, t.height);
  timer.mark("read back");
  if (settings_.object_ids) result.object_ids = read_object_ids(gl, t);

  // Labels, on top, at the final resolution; their halos knock out the ink
  // under them, showing the surfaces there.
  const std::optional<Image> surfaces = halo_surfaces(figure, label_views, paper);
  if (surfaces) timer.mark("surfaces under halos");
  for (size_t i = 0; i < list.panels.size(); ++i) {
    const draw::Panel& panel = list.panels[i];
    const draw::ViewTransform& vt = label_views[i];
    for (const auto& l : panel.labels) {
      composite_label(result.image, panel.viewport, l, draw::label_anchor_px(l, vt), px_per_pt_1x, paper, result.warnings,
                      settings_.object_ids ? &result.object_ids : nullptr, surfaces ? &*surfaces : nullptr);
    }
  }
  timer.mark("labels");
  return result;
}

// What the labels' halos show (docs/decisions.md, "Halos knock out ink, not
// surfaces"): the figure's surfaces alone, composited as the raster passes
// composite them, so that where no ink is the image and this agree byte for
// byte. Only panels whose surfaces reach under a halo are drawn (the rest stay
// paper); nullopt when no halo lies on a surface, where the paper is what the
// halos show, as it always was.
std::optional<Image> Renderer::halo_surfaces(const draw::SeenFigure& figure,
                                             const std::vector<draw::ViewTransform>& label_views,
                                             const draw::Rgba& paper) {
  const draw::DrawList& list = figure.list;
  const int S = settings_.supersample;
  const double px_per_pt = draw::points_to_pixels(1.0, list.dpi);
  std::vector<std::optional<PanelWork>> works(list.panels.size());
  bool any = false;
  for (size_t i = 0; i < list.panels.size(); ++i) {
    const draw::Panel& panel = list.panels[i];
    if (panel.viewport.width <= 0 || panel.viewport.height <= 0 || panel.labels.empty()) continue;
    PanelWork work = prepare_surfaces(panel, figure.views[i], S);
    PixelRect reach = work.opaque_rect;
    for (const PixelRect& r : work.translucent_rects) reach.add(r);
    std::vector<PixelRect> halos;
    for (const auto& l : panel.labels) {
      const PixelRect h = label_halo_rect(l, draw::label_anchor_px(l, label_views[i]), px_per_pt);
      if (reach.overlaps(PixelRect{h.x0 * S, h.y0 * S, h.x1 * S, h.y1 * S})) halos.push_back({h.x0 * S, h.y0 * S, h.x1 * S, h.y1 * S});
    }
    if (halos.empty()) continue;
    // The opaque surfaces are multisampled and resolved in the tiles under a halo alone.
    std::erase_if(work.opaque_tiles, [&](const PixelRect& tile) {
      return std::none_of(halos.begin(), halos.end(), [&](const PixelRect& h) { return h.overlaps(tile); });
    });
    works[i] = std::move(work);
    any = true;
  }
  if (!any) return std::nullopt;
  GpuResources& r = *resources_;
  const GlApi& gl = r.gl;
  begin(list, S, paper, /*clear_ids=*/false);
  const int H = r.targets.height * S;
  for (size_t i = 0; i < list.panels.size(); ++i) {
    if (!works[i]) continue;
    PanelPasses passes(r, *works[i], list.panels[i], H, S, px_per_pt, paper);
    passes.upload();
    passes.opaque(settings_.msaa);
    passes.translucent(settings_.max_layers);
    gl.Disable(GL_DEPTH_TEST);
    gl.Disable(GL_BLEND);
  }
  downsample(r, S);
  return read_image(gl, r.targets.width, r.targets.height);
}

SurfaceLayers Renderer::render_surface_layers(const draw::SeenFigure& figure, bool cone_arrows_depth_only) {
  const draw::DrawList& list = figure.list;
  if (auto why = check_limits(list, settings_)) throw RenderError(*why);
  ++surface_passes;
  GpuResources& r = *resources_;
  const GlApi& gl = r.gl;
  const draw::Rgba clear{0, 0, 0, 0};
  begin(list, 1, clear);
  RenderTargets& t = r.targets;
  const double px_per_pt = draw::points_to_pixels(1.0, list.dpi);
  SurfaceLayers out;
  out.panels.resize(list.panels.size());
  // The opaque surfaces of every panel first, then each panel's translucent
  // layers: the panels do not overlap, so each keeps its part of the opaque
  // depth while the others are drawn.
  std::vector<PanelWork> works(list.panels.size());
  for (size_t i = 0; i < list.panels.size(); ++i) {
    const draw::Panel& panel = list.panels[i];
    if (panel.viewport.width <= 0 || panel.viewport.height <= 0) continue;
    works[i] = prepare_panel(panel, figure.views[i], 1, px_per_pt, cone_arrows_depth_only);
    works[i].ink.clear();  // the surfaces alone
    PanelPasses passes(r, works[i], panel, t.height, 1, px_per_pt, clear);
    passes.upload();
    passes.opaque(settings_.msaa);
    PanelDepth& d = out.panels[i];
    d.viewport = works[i].view_1x.viewport;
    d.view = works[i].view_1x;
    d.near = works[i].near;
    d.far = works[i].far;
    d.orthographic = panel.camera.projection == draw::Projection::orthographic;
    d.has_opaque = !works[i].opaque.empty();
    gl.BindFramebuffer(GL_FRAMEBUFFER, t.fbo_opaque.id());
    d.opaque = passes.read_depth();
  }
  downsample(r, 1);
  out.opaque = read_image(gl, t.width, t.height);
  for (size_t i = 0; i < list.panels.size(); ++i) {
    const draw::Panel& panel = list.panels[i];
    if (panel.viewport.width <= 0 || panel.viewport.height <= 0 || works[i].translucent.empty()) continue;
    PanelPasses passes(r, works[i], panel, t.height, 1, px_per_pt, clear);
    passes.upload();
    PanelDepth& d = out.panels[i];
    passes.set_layer_hooks({[&] {
                              gl.ClearColor(0, 0, 0, 0);
                              gl.Clear(GL_COLOR_BUFFER_BIT);  // the layer's colour alone
                            },
                            [&] {
                              d.layer_depths.push_back(passes.read_depth());
                              d.layers.push_back(passes.read_colour());
                            }});
    passes.translucent(settings_.max_layers);
    if (!works[i].decided_heads.empty()) {
      gl.BindFramebuffer(GL_FRAMEBUFFER, t.fbo_decided.id());
      d.decided = passes.read_depth();
    }
  }
  gl.Disable(GL_DEPTH_TEST);
  gl.Disable(GL_BLEND);
  return out;
}

}  // namespace geofig::render
