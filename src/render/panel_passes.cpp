#include "render/panel_passes.h"

#include <algorithm>

#include <Eigen/Core>

#include "draw/look.h"
#include "render/mesh_lighting.h"

namespace geofig::render {

using draw::Vec3;

PanelPasses::PanelPasses(GpuResources& r, const PanelWork& work, const draw::Panel& panel, int target_height,
                         int factor, double px_per_pt, const draw::Rgba& paper)
    : r_(r), gl_(r.gl), t_(r.targets), work_(work), cam_(panel.camera), vp_(work.view.viewport),
      gl_y_(target_height - vp_.y - vp_.height), target_height_(target_height), factor_(factor),
      px_per_pt_(px_per_pt), paper_(paper), prev_depth_(r.targets.opaque_depth.id()) {
  const MeshLights lights = mesh_lights(cam_);
  key_ = lights.key;
  fill_ = lights.fill;
}

void PanelPasses::upload() {
  gl_.BindVertexArray(r_.mesh_vao.id());
  gl_.BindBuffer(GL_ARRAY_BUFFER, r_.mesh_vbo.id());  // not VAO state: bind the buffer meant
  gl_.BufferData(GL_ARRAY_BUFFER, GLsizeiptr(work_.mesh_vertices.size() * sizeof(MeshVertex)),
                 work_.mesh_vertices.data(), GL_STREAM_DRAW);
  gl_.BufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(work_.mesh_indices.size() * sizeof(uint32_t)),
                 work_.mesh_indices.data(), GL_STREAM_DRAW);
  gl_.BindVertexArray(r_.ink_vao.id());
  gl_.BindBuffer(GL_ARRAY_BUFFER, r_.ink_vbo.id());
  gl_.BufferData(GL_ARRAY_BUFFER, GLsizeiptr(work_.ink.size() * sizeof(InkVertex)), work_.ink.data(), GL_STREAM_DRAW);
  // Made before any pass: making it binds a texture and a framebuffer.
  if (std::any_of(work_.ink_stages.begin(), work_.ink_stages.end(), [](const InkStage& s) { return s.one_coverage; }))
    ensure_ink_scratch(gl_, t_);
  gl_.Enable(GL_SCISSOR_TEST);
  gl_.Scissor(vp_.x, gl_y_, vp_.width, vp_.height);
  gl_.Viewport(vp_.x, gl_y_, vp_.width, vp_.height);
}

void PanelPasses::use_mesh_program(const MeshPassState& state) {
  const bool opaque = state.pass == MeshPass::opaque;
  (opaque ? r_.opaque_mesh : r_.mesh).use();
  mesh_u_ = opaque ? &r_.opaque_mesh_u : &r_.mesh_u;
  const MeshUniforms& u = *mesh_u_;
  u.world_to_clip.set(work_.view.world_to_clip.cast<float>());
  u.eye.set(cam_.eye.cast<float>());
  u.key_dir.set(key_.cast<float>());
  u.fill_dir.set(fill_.cast<float>());
  u.id_mode.set(IdMode::color);
  if (opaque) return;
  const PeelUniforms& p = r_.peel_u;
  p.peel.set(state.pass);
  p.first_layer.set(state.first_layer ? 1 : 0);
  p.depth_only.set(state.depth_only ? 1 : 0);
  p.face.set(state.faces);
  p.opaque_depth.set(0);
  p.has_opaque.set(work_.opaque.empty() ? 0 : 1);
  p.prev_depth.set(1);
  p.decided_depth.set(4);
  p.has_decided.set(has_decided_ ? 1 : 0);
  p.once.set(0);
  p.once_depth.set(5);
  p.once_id.set(6);
  gl_.ActiveTexture(GL_TEXTURE5);
  gl_.BindTexture(GL_TEXTURE_2D, has_once_ ? t_.once_depth.id() : t_.opaque_depth.id());
  gl_.ActiveTexture(GL_TEXTURE6);
  gl_.BindTexture(GL_TEXTURE_2D, has_once_ ? t_.once_id.id() : t_.color.id());
  gl_.ActiveTexture(GL_TEXTURE4);
  gl_.BindTexture(GL_TEXTURE_2D, has_decided_ ? t_.decided_depth.id() : t_.opaque_depth.id());
  gl_.ActiveTexture(GL_TEXTURE0);
  gl_.BindTexture(GL_TEXTURE_2D, t_.opaque_depth.id());
  gl_.ActiveTexture(GL_TEXTURE1);
  gl_.BindTexture(GL_TEXTURE_2D, state.prev_depth);
}

void PanelPasses::draw_meshes(const std::vector<MeshDraw>& draws) {
  gl_.BindVertexArray(r_.mesh_vao.id());
  for (const MeshDraw& d : draws) {
    const uint32_t id = uint32_t(d.object_id);
    mesh_u_->id.set(Eigen::Vector4f(float(id & 255u) / 255.0f, float((id >> 8) & 255u) / 255.0f,
                                    float((id >> 16) & 255u) / 255.0f, 1.0f));
    mesh_u_->color.set(Eigen::Vector4f(d.color.r, d.color.g, d.color.b, d.color.a));
    mesh_u_->shading.set(d.shading);
    if (mesh_u_ == &r_.mesh_u) r_.peel_u.once.set(d.once && has_once_ ? 1 : 0);
    if (d.depth_only) gl_.ColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    gl_.DrawElementsBaseVertex(GL_TRIANGLES, d.index_count, GL_UNSIGNED_INT,
                               reinterpret_cast<void*>(d.index_offset * sizeof(uint32_t)), d.base_vertex);
    if (d.depth_only) gl_.ColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  }
}

void PanelPasses::draw_ink(InkPass pass, GLuint prev_depth, GLuint layer_depth, IdMode id_mode) {
  if (work_.ink.empty()) return;
  const InkUniforms& u = r_.ink_u;
  r_.ink.use();
  u.id_mode.set(id_mode);
  u.viewport.set(Eigen::Vector4f(float(vp_.x), float(vp_.y), float(vp_.width), float(vp_.height)));
  u.pass.set(pass);
  u.near.set(float(work_.near));
  u.far.set(float(work_.far));
  u.ortho.set(cam_.projection == draw::Projection::orthographic ? 1 : 0);
  const std::vector<double> dash = draw::look::hidden_dash_px(px_per_pt_ * factor_);
  u.hidden_dash.set(Eigen::Vector4f(float(dash[0]), float(dash[1]), 0.0f, 0.0f));
  u.hidden_fade.set(draw::look::kHiddenFade);
  u.paper.set(Eigen::Vector3f(paper_.r, paper_.g, paper_.b));
  u.opaque_depth.set(0);
  u.has_opaque.set(work_.opaque.empty() ? 0 : 1);
  u.prev_depth.set(1);
  u.prev_is_opaque.set(prev_depth == t_.opaque_depth.id() ? 1 : 0);
  u.layer_depth.set(2);
  u.nearest_depth.set(3);
  u.has_nearest.set(has_nearest_ ? 1 : 0);
  gl_.ActiveTexture(GL_TEXTURE3);
  gl_.BindTexture(GL_TEXTURE_2D, has_nearest_ ? t_.nearest_depth.id() : t_.opaque_depth.id());
  gl_.ActiveTexture(GL_TEXTURE0);
  gl_.BindTexture(GL_TEXTURE_2D, t_.opaque_depth.id());
  gl_.ActiveTexture(GL_TEXTURE1);
  gl_.BindTexture(GL_TEXTURE_2D, prev_depth);
  gl_.ActiveTexture(GL_TEXTURE2);
  gl_.BindTexture(GL_TEXTURE_2D, layer_depth);
  gl_.BindVertexArray(r_.ink_vao.id());
  if (id_mode == IdMode::object_id) {
    gl_.DrawArrays(GL_TRIANGLES, 0, GLsizei(work_.ink.size()));  // ids are written, not blended: one draw
    return;
  }
  for (const InkStage& stage : work_.ink_stages) {
    if (stage.one_coverage) draw_one_coverage(stage);
    else gl_.DrawArrays(GL_TRIANGLES, GLsizei(stage.begin), GLsizei(stage.end - stage.begin));
  }
}

void PanelPasses::scissor_box(const PixelRect& box) {
  const PixelRect b = box.clipped(vp_);
  gl_.Scissor(b.x0, target_height_ - b.y1, std::max(0, b.x1 - b.x0), std::max(0, b.y1 - b.y0));
}

// A stage of items that draw several quads (render/ink_stages.h): their
// quads into the scratch target with MAX blending, so each pixel holds the
// largest coverage of its item there (the items of a stage lie apart), then
// the scratch laid down once over each item's box with the pass's blending.
// The ink program is bound, its textures and the pass's target and blending set.
void PanelPasses::draw_one_coverage(const InkStage& stage) {
  GLint target = 0, src_rgb = 0, dst_rgb = 0, src_a = 0, dst_a = 0;
  gl_.GetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &target);
  gl_.GetIntegerv(GL_BLEND_SRC_RGB, &src_rgb);
  gl_.GetIntegerv(GL_BLEND_DST_RGB, &dst_rgb);
  gl_.GetIntegerv(GL_BLEND_SRC_ALPHA, &src_a);
  gl_.GetIntegerv(GL_BLEND_DST_ALPHA, &dst_a);
  gl_.BindFramebuffer(GL_FRAMEBUFFER, t_.fbo_ink_scratch.id());
  gl_.ClearColor(0, 0, 0, 0);
  for (const PixelRect& box : stage.boxes) {
    scissor_box(box);
    gl_.Clear(GL_COLOR_BUFFER_BIT);
  }
  gl_.Scissor(vp_.x, gl_y_, vp_.width, vp_.height);
  gl_.BlendEquation(GL_MAX);
  gl_.DrawArrays(GL_TRIANGLES, GLsizei(stage.begin), GLsizei(stage.end - stage.begin));
  gl_.BlendEquation(GL_FUNC_ADD);
  gl_.BindFramebuffer(GL_FRAMEBUFFER, GLuint(target));
  gl_.BlendFuncSeparate(GLenum(src_rgb), GLenum(dst_rgb), GLenum(src_a), GLenum(dst_a));
  r_.ink_composite.use();
  r_.ink_composite_u.scratch.set(5);
  gl_.ActiveTexture(GL_TEXTURE5);
  gl_.BindTexture(GL_TEXTURE_2D, t_.ink_scratch.id());
  gl_.ActiveTexture(GL_TEXTURE0);
  gl_.BindVertexArray(r_.empty_vao.id());
  for (const PixelRect& box : stage.boxes) {
    scissor_box(box);
    gl_.DrawArrays(GL_TRIANGLES, 0, 3);  // the viewport, as far as the scissor lets it
  }
  gl_.Scissor(vp_.x, gl_y_, vp_.width, vp_.height);
  r_.ink.use();
  gl_.BindVertexArray(r_.ink_vao.id());
}

void PanelPasses::opaque(int msaa_samples) {
  // Outside the opaque meshes' screen rectangle the panel is paper at depth 1,
  // so the costly multisampled target covers that rectangle alone; and within
  // it, only the tiles the triangles touch are cleared and resolved
  // (render/opaque_tiles.h): the rest stays paper at depth 1 as cleared.
  gl_.BindFramebuffer(GL_FRAMEBUFFER, t_.fbo_opaque.id());
  gl_.ClearDepth(1.0);
  gl_.Clear(GL_DEPTH_BUFFER_BIT);
  gl_.Enable(GL_DEPTH_TEST);
  gl_.DepthFunc(GL_LESS);
  gl_.DepthMask(GL_TRUE);
  gl_.Disable(GL_BLEND);
  const PixelRect orect = work_.opaque_rect.clipped(vp_);
  const bool msaa = msaa_samples > 1 && !orect.empty();
  const int H = target_height_;
  const int ox0 = orect.x0, oy0 = H - orect.y1;  // GL window coordinates
  const int ow = orect.x1 - orect.x0, oh = orect.y1 - orect.y0;
  // A tile of the opaque rectangle in GL window coordinates.
  const auto window = [&](const PixelRect& r) { return PixelRect{r.x0, H - r.y1, r.x1, H - r.y0}; };
  if (msaa) {
    // The multisampled target holds the rectangle alone, at its own origin:
    // the viewport moves by the rectangle's corner, a whole number of pixels.
    ensure_multisampled(gl_, t_, ow, oh);
    gl_.BindFramebuffer(GL_FRAMEBUFFER, t_.fbo_msaa.id());
    gl_.Viewport(vp_.x - ox0, gl_y_ - oy0, vp_.width, vp_.height);
    gl_.ClearColor(paper_.r, paper_.g, paper_.b, paper_.a);
    for (const PixelRect& tile : work_.opaque_tiles) {
      const PixelRect w = window(tile);
      gl_.Scissor(w.x0 - ox0, w.y0 - oy0, w.x1 - w.x0, w.y1 - w.y0);
      gl_.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    }
    // Drawn within the tiles' box alone: only the tiles are resolved.
    PixelRect box;
    for (const PixelRect& tile : work_.opaque_tiles) box.add(tile);
    const PixelRect w = window(box);
    gl_.Scissor(w.x0 - ox0, w.y0 - oy0, w.x1 - w.x0, w.y1 - w.y0);
  }
  use_mesh_program({});  // the opaque pass
  draw_meshes(work_.opaque);
  if (!msaa) return;
  gl_.BindFramebuffer(GL_FRAMEBUFFER, t_.fbo_opaque.id());
  gl_.DepthFunc(GL_ALWAYS);
  r_.resolve.use();
  r_.resolve_u.color.set(0);
  r_.resolve_u.depth.set(1);
  r_.resolve_u.origin.set(Eigen::Vector2f(float(ox0), float(oy0)));
  r_.resolve_u.samples.set(t_.samples);
  gl_.ActiveTexture(GL_TEXTURE0);
  gl_.BindTexture(GL_TEXTURE_2D_MULTISAMPLE, t_.msaa_color.id());
  gl_.ActiveTexture(GL_TEXTURE1);
  gl_.BindTexture(GL_TEXTURE_2D_MULTISAMPLE, t_.msaa_depth.id());
  gl_.BindVertexArray(r_.empty_vao.id());
  for (const PixelRect& tile : work_.opaque_tiles) resolve_multisampled(window(tile));
  gl_.DepthFunc(GL_LESS);
  gl_.Viewport(vp_.x, gl_y_, vp_.width, vp_.height);
  gl_.Scissor(vp_.x, gl_y_, vp_.width, vp_.height);
}

// One tile `w` (GL window coordinates) of the multisampled rectangle, resolved
// into the single-sampled opaque target (shaders/resolve.frag): its colour and
// its depth, which the ink passes read. The resolve program is bound.
void PanelPasses::resolve_multisampled(const PixelRect& w) {
  gl_.Viewport(w.x0, w.y0, w.x1 - w.x0, w.y1 - w.y0);
  gl_.Scissor(w.x0, w.y0, w.x1 - w.x0, w.y1 - w.y0);
  gl_.DrawArrays(GL_TRIANGLES, 0, 3);
}

void PanelPasses::hidden_ink() {
  gl_.BindFramebuffer(GL_FRAMEBUFFER, t_.fbo_color.id());
  gl_.Disable(GL_DEPTH_TEST);
  gl_.Enable(GL_BLEND);
  gl_.BlendEquation(GL_FUNC_ADD);
  gl_.BlendFuncSeparate(GL_ONE, GL_ONE_MINUS_SRC_ALPHA, GL_ZERO, GL_ONE);
  if (!work_.opaque.empty()) draw_ink(InkPass::hidden, t_.opaque_depth.id(), t_.opaque_depth.id());
}

// One layer: its depth (the `pick` fragment of each pixel among those the
// mesh program lets through), the ink behind it, then its colour over that.
bool PanelPasses::peel_layer(int cur, double clear, GLenum pick, bool first, Faces faces) {
  gl_.BindFramebuffer(GL_FRAMEBUFFER, t_.fbo_peel[cur].id());
  gl_.Enable(GL_DEPTH_TEST);
  gl_.ColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
  gl_.DepthMask(GL_TRUE);
  gl_.ClearDepth(clear);
  gl_.Clear(GL_DEPTH_BUFFER_BIT);
  gl_.DepthFunc(pick);
  gl_.Disable(GL_BLEND);
  gl_.BeginQuery(GL_ANY_SAMPLES_PASSED, r_.query.id());
  use_mesh_program({MeshPass::peel, first, prev_depth_, /*depth_only=*/true, faces});
  draw_meshes(work_.translucent);
  gl_.EndQuery(GL_ANY_SAMPLES_PASSED);
  GLuint any = 0;
  gl_.GetQueryObjectuiv(r_.query.id(), GL_QUERY_RESULT, &any);
  gl_.ColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  if (!any) return false;
  gl_.Enable(GL_BLEND);
  // Over, in premultiplied colour and in alpha alike: on an opaque paper the
  // alpha stays 1; on a clear one (the surface layers of vector output) it
  // becomes the layers' own coverage.
  gl_.BlendFuncSeparate(GL_ONE, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  gl_.BindFramebuffer(GL_FRAMEBUFFER, t_.fbo_color.id());
  gl_.Disable(GL_DEPTH_TEST);
  draw_ink(InkPass::between_layers, prev_depth_, t_.peel_depth[cur].id());
  gl_.BindFramebuffer(GL_FRAMEBUFFER, t_.fbo_peel[cur].id());
  if (hooks_.before_colour) hooks_.before_colour();
  gl_.Enable(GL_DEPTH_TEST);
  gl_.DepthMask(GL_FALSE);
  gl_.DepthFunc(GL_EQUAL);
  use_mesh_program({MeshPass::peel, first, prev_depth_, /*depth_only=*/false, faces});
  draw_meshes(work_.translucent);
  if (hooks_.after_colour) hooks_.after_colour();
  prev_depth_ = t_.peel_depth[cur].id();
  return true;
}

// When every translucent mesh bounds a convex body and no two overlap on
// screen, each pixel sees at most one face turned away and one turned
// towards the eye, in that order: two layers, chosen by facing, are exact.
bool PanelPasses::convex_and_apart() const {
  const auto& tr = work_.translucent;
  for (size_t i = 0; i < tr.size(); ++i) {
    if (!tr[i].convex) return false;
    for (size_t j = 0; j < i; ++j) {
      if (work_.translucent_rects[i].overlaps(work_.translucent_rects[j])) return false;
    }
  }
  return true;
}

// The nearest translucent surface in front of the opaque ones at each pixel
// (1 where there is none): ink is decided at one place for a whole part of it
// (a point at its centre, a stroke along its centre line, a head at its
// centroid: draw/look.h), and where it is in front of every surface there it
// goes after every layer, so a layer whose silhouette crosses the dot or the
// stroke's width does not dim the part of it inside (docs/decisions.md, "Ink
// on glass").
void PanelPasses::nearest_translucent() {
  ensure_nearest(gl_, t_);
  gl_.BindFramebuffer(GL_FRAMEBUFFER, t_.fbo_nearest.id());
  gl_.Enable(GL_DEPTH_TEST);
  gl_.ColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
  gl_.DepthMask(GL_TRUE);
  gl_.ClearDepth(1.0);
  gl_.Clear(GL_DEPTH_BUFFER_BIT);
  gl_.DepthFunc(GL_LESS);
  gl_.Disable(GL_BLEND);
  use_mesh_program({MeshPass::peel, /*first_layer=*/true, prev_depth_, /*depth_only=*/true, Faces::all});
  draw_meshes(work_.translucent);
  gl_.ColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  has_nearest_ = true;
}

// The nearest surface of the faint cone arrows composited once
// (MeshDraw::once) in front of the opaque surfaces, its depth and whose it is,
// for the layers to leave out the rest of that arrow there.
void PanelPasses::once_surfaces() {
  std::vector<MeshDraw> once;
  for (const MeshDraw& d : work_.translucent) {
    if (d.once) once.push_back(d);
  }
  if (once.empty()) return;
  ensure_once_depth(gl_, t_);
  gl_.BindFramebuffer(GL_FRAMEBUFFER, t_.fbo_once.id());
  gl_.Enable(GL_DEPTH_TEST);
  gl_.DepthMask(GL_TRUE);
  gl_.ClearDepth(1.0);
  gl_.ClearColor(0, 0, 0, 0);  // no arrow: an id's alpha is 1
  gl_.Clear(GL_DEPTH_BUFFER_BIT | GL_COLOR_BUFFER_BIT);
  gl_.DepthFunc(GL_LESS);
  gl_.Disable(GL_BLEND);
  use_mesh_program({MeshPass::peel, /*first_layer=*/true, prev_depth_, /*depth_only=*/false, Faces::all});
  mesh_u_->id_mode.set(IdMode::object_id);
  draw_meshes(once);
  mesh_u_->id_mode.set(IdMode::color);
  has_once_ = true;
}

// Over the pixels of each cone head that a translucent surface cuts, the one
// depth the translucent surfaces are held against there instead of the
// opaque depth (a shaft lying in glass: its own depth moved by one offset) (shaders/decided_depth.frag, draw/whole_head.h): the surface
// is then over the whole head or none of it, as it stands at the head's
// anchor, never cutting it in two tones. 1 elsewhere: the opaque depth holds.
void PanelPasses::decided_heads() {
  ensure_decided_depth(gl_, t_);
  gl_.BindFramebuffer(GL_FRAMEBUFFER, t_.fbo_decided.id());
  gl_.ColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
  gl_.Enable(GL_DEPTH_TEST);
  gl_.DepthMask(GL_TRUE);
  gl_.ClearDepth(1.0);
  gl_.Clear(GL_DEPTH_BUFFER_BIT);
  gl_.DepthFunc(GL_ALWAYS);
  gl_.Disable(GL_BLEND);
  r_.decided_depth.use();
  const DecidedDepthUniforms& u = r_.decided_depth_u;
  u.world_to_clip.set(work_.view.world_to_clip.cast<float>());
  u.opaque_depth.set(0);
  gl_.ActiveTexture(GL_TEXTURE0);
  gl_.BindTexture(GL_TEXTURE_2D, t_.opaque_depth.id());
  gl_.BindVertexArray(r_.mesh_vao.id());
  for (const DecidedHead& h : work_.decided_heads) {
    u.decided_depth.set(h.depth);
    u.shift.set(Eigen::Vector4f(float(h.shift.x()), float(h.shift.y()), float(h.shift.z()), h.shifted ? 1.0f : 0.0f));
    gl_.DrawElementsBaseVertex(GL_TRIANGLES, h.index_count, GL_UNSIGNED_INT,
                               reinterpret_cast<void*>(h.index_offset * sizeof(uint32_t)), h.base_vertex);
  }
  gl_.ColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  gl_.DepthFunc(GL_LESS);
  has_decided_ = true;
}

int PanelPasses::translucent(int max_layers) {
  if (work_.translucent.empty()) return 0;
  ensure_peeling(gl_, t_);
  if (!work_.decided_heads.empty()) decided_heads();
  if (!work_.ink.empty()) nearest_translucent();
  once_surfaces();
  if (convex_and_apart()) {
    // Back faces: cleared to 1 so that where there is none, no ink lies behind one.
    peel_layer(0, 1.0, GL_LESS, true, Faces::facing_away);
    // Front faces: cleared to 0, so that where there is none, the rest of the ink comes here.
    peel_layer(1, 0.0, GL_GREATER, true, Faces::facing_eye);
    return 0;
  }
  int layer = 0;
  for (; layer < max_layers; ++layer) {
    if (!peel_layer(layer % 2, 0.0, GL_GREATER, layer == 0, Faces::all)) break;
  }
  return layer;
}

void PanelPasses::front_ink() {
  gl_.BindFramebuffer(GL_FRAMEBUFFER, t_.fbo_color.id());
  gl_.Disable(GL_DEPTH_TEST);
  gl_.Enable(GL_BLEND);
  gl_.BlendFuncSeparate(GL_ONE, GL_ONE_MINUS_SRC_ALPHA, GL_ZERO, GL_ONE);
  draw_ink(InkPass::front, prev_depth_, prev_depth_);
  gl_.DepthMask(GL_TRUE);
}

void PanelPasses::object_ids() {
  gl_.BindFramebuffer(GL_FRAMEBUFFER, t_.fbo_ids.id());
  gl_.Disable(GL_BLEND);
  gl_.Enable(GL_DEPTH_TEST);
  gl_.DepthFunc(GL_LESS);
  gl_.DepthMask(GL_TRUE);
  gl_.ClearDepth(1.0);
  gl_.Clear(GL_DEPTH_BUFFER_BIT);
  use_mesh_program({});  // as the opaque pass, writing ids
  mesh_u_->id_mode.set(IdMode::object_id);
  draw_meshes(work_.opaque);
  draw_meshes(work_.translucent);
  gl_.Disable(GL_DEPTH_TEST);
  if (!work_.opaque.empty()) draw_ink(InkPass::hidden, t_.opaque_depth.id(), t_.opaque_depth.id(), IdMode::object_id);
  draw_ink(InkPass::front, t_.opaque_depth.id(), t_.opaque_depth.id(), IdMode::object_id);
}

std::vector<float> PanelPasses::read_depth() const {
  std::vector<float> raw(size_t(vp_.width) * size_t(vp_.height));
  gl_.PixelStorei(GL_PACK_ALIGNMENT, 4);
  gl_.ReadPixels(vp_.x, gl_y_, vp_.width, vp_.height, GL_DEPTH_COMPONENT, GL_FLOAT, raw.data());
  std::vector<float> rows(raw.size());
  const size_t w = size_t(vp_.width);
  for (int y = 0; y < vp_.height; ++y) {  // GL's rows are bottom-up
    std::copy_n(&raw[size_t(vp_.height - 1 - y) * w], w, &rows[size_t(y) * w]);
  }
  return rows;
}

Image PanelPasses::read_colour() const {
  Image img;
  img.width = vp_.width;
  img.height = vp_.height;
  std::vector<uint8_t> raw(size_t(vp_.width) * size_t(vp_.height) * 4);
  gl_.PixelStorei(GL_PACK_ALIGNMENT, 1);
  gl_.ReadPixels(vp_.x, gl_y_, vp_.width, vp_.height, GL_RGBA, GL_UNSIGNED_BYTE, raw.data());
  img.rgba.resize(raw.size());
  const size_t row = size_t(vp_.width) * 4;
  for (int y = 0; y < vp_.height; ++y) std::copy_n(&raw[size_t(vp_.height - 1 - y) * row], row, &img.rgba[size_t(y) * row]);
  return img;
}

}  // namespace geofig::render
