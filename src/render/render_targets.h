// The offscreen targets a Renderer draws into, made for one image size and
// supersampling factor and kept while they stay (measured: the first touch
// of fresh memory is the largest cost of a one-figure process, so buffers are
// reused across figures and frames).
//
// The colour and opaque depth every figure needs are made by ensure_targets;
// the rest only when a figure has what they serve, since llvmpipe clears each
// new buffer: multisampling only for opaque surfaces, and only as large as
// their screen rectangle; the two peel depths only for translucent surfaces,
// and the nearest translucent depth only when ink lies among them (not for the
// surface layers of vector output, drawn without ink); the final colour only
// when supersampling.
#pragma once

#include "render/gl_object.h"

namespace geofig::render {

struct RenderTargets {
  int width = 0, height = 0, factor = 0, samples = 0;  // the image, its supersampling, MSAA samples
  GlObject color, opaque_depth, fbo_opaque, fbo_color;  // at width x height x factor²
  GlObject msaa_color, msaa_depth, fbo_msaa;             // opaque surfaces, multisampled
  int msaa_width = 0, msaa_height = 0;                   // as large as the largest opaque rectangle so far
  GlObject peel_depth[2], fbo_peel[2];                   // translucent layers, alternating
  GlObject nearest_depth, fbo_nearest;                   // the nearest translucent surface, for ink decided whole
  GlObject decided_depth, fbo_decided;                   // cone heads decided whole against glass (only where a panel has one)
  GlObject once_id, once_depth, fbo_once;                // the nearest faint cone arrow's id and depth (only where a panel has one)
  GlObject final_color, fbo_final;                       // the downsampled image
  GlObject ink_scratch, fbo_ink_scratch;                 // an item's ink before it is composited once (render/ink_stages.h)
  bool with_ids = false;
  GlObject ids_color, ids_depth, fbo_ids;                // the object-id pass
};

// Makes t fit an image of w x h pixels supersampled by `factor`; keeps it when it already does.
void ensure_targets(const GlApi& gl, RenderTargets& t, int w, int h, int factor, int samples, bool with_ids);

// Multisampled colour and depth for a w x h rectangle of the target; grown, never shrunk,
// so the frames of an animation reuse one. Throws RenderError when the samples are not offered.
void ensure_multisampled(const GlApi& gl, RenderTargets& t, int w, int h);

void ensure_peeling(const GlApi& gl, RenderTargets& t);
void ensure_nearest(const GlApi& gl, RenderTargets& t);
void ensure_once_depth(const GlApi& gl, RenderTargets& t);
void ensure_decided_depth(const GlApi& gl, RenderTargets& t);
void ensure_downsampled(const GlApi& gl, RenderTargets& t);
// Its contents are not kept: each use clears the boxes it draws into first.
void ensure_ink_scratch(const GlApi& gl, RenderTargets& t);

}  // namespace geofig::render
