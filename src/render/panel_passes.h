// The GPU passes of one panel (see renderer.h), in the order the Renderer
// runs them:
//   1. opaque: opaque surfaces, multisampled in the tiles their triangles
//      touch, resolved into the colour and depth the later passes read;
//   2. hidden_ink: ink behind opaque surfaces, in each primitive's hidden style;
//   3. translucent: translucent surfaces peeled back to front, the ink lying
//      between two layers composited before the nearer one, so ink shows
//      through translucent surfaces, dimmed;
//   4. front_ink: the ink in front of every layer;
//   5. object_ids: which object is in front at each pixel (for `geofig check`).
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "draw/draw_list.h"
#include "render/gpu_resources.h"
#include "render/image.h"
#include "render/panel_work.h"
#include "render/shader_contract.h"

namespace geofig::render {

class PanelPasses {
 public:
  // target_height: the supersampled target's height (GL counts rows bottom-up);
  // px_per_pt: at 1x; factor: the supersampling.
  PanelPasses(GpuResources& r, const PanelWork& work, const draw::Panel& panel, int target_height, int factor,
              double px_per_pt, const draw::Rgba& paper);

  void upload();  // the panel's meshes and ink into the GL buffers; sets its viewport and scissor
  void opaque(int msaa_samples);
  void hidden_ink();
  // Returns the number of layers peeled (max_layers when stopped there).
  int translucent(int max_layers);
  void front_ink();
  void object_ids();
  // Vector output (Renderer::render_surface_layers): each translucent layer
  // on its own. `before_colour` runs when the layer's depth is known, before
  // its colour is composited (into the bound framebuffer, which holds that
  // depth); `after_colour` once it is.
  struct LayerHooks {
    std::function<void()> before_colour;
    std::function<void()> after_colour;
  };
  void set_layer_hooks(LayerHooks hooks) { hooks_ = std::move(hooks); }
  // Of the panel's viewport, rows top down, from the bound framebuffer: its
  // window depth per pixel; its premultiplied colour.
  std::vector<float> read_depth() const;
  Image read_colour() const;

 private:
  // The state of the mesh program for one pass (mesh.frag's uniforms).
  struct MeshPassState {
    MeshPass pass = MeshPass::opaque;
    bool first_layer = true;  // peeling: no layer in front to peel behind yet
    GLuint prev_depth = 0;    // peeling: the depth of the layer before (not read when first_layer)
    bool depth_only = false;  // a peel pass that writes depth alone
    Faces faces = Faces::all;
  };
  void use_mesh_program(const MeshPassState& state);
  void resolve_multisampled(const PixelRect& window_tile);
  void draw_meshes(const std::vector<MeshDraw>& draws);
  void draw_ink(InkPass pass, GLuint prev_depth, GLuint layer_depth, IdMode id_mode = IdMode::color);
  void draw_one_coverage(const InkStage& stage);
  void scissor_box(const PixelRect& box);  // of the target (top-down), within the panel
  bool peel_layer(int cur, double clear, GLenum pick, bool first, Faces faces);
  bool convex_and_apart() const;
  void nearest_translucent();
  void decided_heads();
  void once_surfaces();

  GpuResources& r_;
  const GlApi& gl_;
  RenderTargets& t_;
  const PanelWork& work_;
  const draw::Camera& cam_;
  draw::Viewport vp_;  // in the supersampled target, top-down (the work's view)
  int gl_y_;           // the viewport's bottom row in GL's bottom-up window coordinates
  int target_height_, factor_;
  double px_per_pt_;
  draw::Rgba paper_;
  draw::Vec3 key_, fill_;  // towards the two soft lights near the camera
  LayerHooks hooks_;
  GLuint prev_depth_ = 0;  // the layer behind the next one (opaque depth at first)
  bool has_nearest_ = false;  // t_.nearest_depth holds this panel's nearest translucent depth
  bool has_decided_ = false;  // t_.decided_depth holds this panel's cone heads decided whole
  bool has_once_ = false;     // t_.once_depth holds the nearest surface of this panel's faint cone arrows
  const MeshUniforms* mesh_u_ = nullptr;  // of the mesh program in use
};

}  // namespace geofig::render
