// What one panel of a DrawList draws, prepared on the CPU for the GPU passes:
// its meshes (cone arrows tessellated into them) in one vertex and index
// buffer, split into opaque and translucent draws with their screen
// rectangles, and its ink (strokes, flat arrows, points, mesh outlines) as
// anti-aliased quads sorted far to near.
#pragma once

#include <cstdint>
#include <vector>

#include "draw/draw_list.h"
#include "draw/camera.h"
#include "draw/panel_view.h"
#include "draw/view_tessellation.h"
#include "render/gl_api.h"
#include "render/ink_builder.h"
#include "render/pixel_rect.h"
#include "render/shader_contract.h"

namespace geofig::render {

struct MeshVertex {
  float position[3];
  float normal[3];
};

// One mesh to draw: a range of the panel's mesh buffers and its style.
struct MeshDraw {
  GLsizei index_count;
  size_t index_offset;  // in indices
  GLint base_vertex;
  draw::Rgba color;
  draw::Shading shading;
  bool convex;
  int object_id;
  bool depth_only = false;  // an opaque cone arrow a vector page paints itself: its depth, no colour
  // A translucent cone arrow, composited once: only its nearest surface at
  // each pixel is laid down, so a faint arrow reads at its opacity rather
  // than its near and far sides (and its shaft inside its head) adding up
  // darker, as flat ink at that opacity does (render/ink_stages.h). The
  // panel's such arrows share one target of the nearest one's depth and id:
  // where one is in front of another on screen, the one behind shows its
  // near and far sides there, as before.
  bool once = false;
};

// An opaque cone head that a translucent surface cuts, decided whole
// (draw/whole_head.h): its triangles, and the one window depth the
// translucent surfaces are held against over its pixels.
// A shaft lying in glass is decided so too (draw::cone_shaft_across_glass),
// its depth moved by `shift` (a world offset along the line of sight) rather
// than made one: it is long, and other glass must stay in front of it or
// behind it along its length.
struct DecidedHead {
  GLsizei index_count;
  size_t index_offset;  // in indices
  GLint base_vertex;
  float depth;  // in front of the glass through it or behind it, and of no other glass at its anchor
  bool shifted = false;  // its own depth moved by `shift` instead of `depth`
  draw::Vec3 shift = draw::Vec3::Zero();
};

struct PanelWork {
  std::vector<MeshVertex> mesh_vertices;
  std::vector<uint32_t> mesh_indices;
  std::vector<MeshDraw> opaque, translucent;
  std::vector<PixelRect> translucent_rects;  // on screen, one per translucent draw
  PixelRect opaque_rect;                     // on screen, all opaque draws
  std::vector<PixelRect> opaque_tiles;       // within it, the tiles their triangles touch (render/opaque_tiles.h)
  std::vector<InkVertex> ink;
  std::vector<InkStage> ink_stages;  // over `ink`, in order (render/ink_stages.h)
  std::vector<DecidedHead> decided_heads;
  double near = 0.1, far = 100;
  draw::ViewTransform view;  // into the supersampled target
  draw::ViewTransform view_1x;  // into the panel's own viewport (the labels)
};

// The panel as `seen` (its view geometry, draw/seen_figure.h), prepared for a
// target supersampled by `factor` (its viewport there is the panel's scaled by
// factor); px_per_pt is at 1x. `cone_arrows_depth_only`: the opaque cone
// arrows are drawn into the depth alone (vector output paints them as shapes).
PanelWork prepare_panel(const draw::Panel& panel, const draw::ViewGeometry& seen, int factor, double px_per_pt,
                        bool cone_arrows_depth_only = false);
// The panel's surfaces alone, as prepare_panel prepares them: no ink and no
// cone arrows (which are ink too). What a label's halo shows through
// (docs/decisions.md, "Halos knock out ink, not surfaces").
PanelWork prepare_surfaces(const draw::Panel& panel, const draw::ViewGeometry& seen, int factor);

}  // namespace geofig::render
