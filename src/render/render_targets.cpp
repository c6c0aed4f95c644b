#include "render/render_targets.h"

#include <algorithm>
#include <cstdio>
#include <string>

#include "render/context.h"

namespace geofig::render {

namespace {

// A multisampled texture, not a renderbuffer: the resolve program reads its samples.
GlObject multisampled_texture(const GlApi& gl, int samples, GLenum format, int w, int h) {
  GlObject t = make_texture(gl);
  gl.BindTexture(GL_TEXTURE_2D_MULTISAMPLE, t.id());
  gl.TexImage2DMultisample(GL_TEXTURE_2D_MULTISAMPLE, samples, format, w, h, GL_TRUE);
  return t;
}

GlObject texture(const GlApi& gl, GLint internal, int w, int h, GLenum format, GLenum type) {
  GlObject t = make_texture(gl);
  gl.BindTexture(GL_TEXTURE_2D, t.id());
  gl.TexImage2D(GL_TEXTURE_2D, 0, internal, w, h, 0, format, type, nullptr);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  return t;
}

GlObject framebuffer(const GlApi& gl, const GlObject* color, const GlObject* depth, const char* what) {
  GlObject f = make_framebuffer(gl);
  gl.BindFramebuffer(GL_FRAMEBUFFER, f.id());
  if (color) gl.FramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, color->id(), 0);
  if (depth) gl.FramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, depth->id(), 0);
  const GLenum status = gl.CheckFramebufferStatus(GL_FRAMEBUFFER);
  if (status != GL_FRAMEBUFFER_COMPLETE) {
    // llvmpipe reports an over-sized target this way, with no GL error (measured on llvmpipe).
    char code[16];
    std::snprintf(code, sizeof code, "0x%04x", status);
    throw RenderError(std::string("the ") + what + " framebuffer is incomplete (status " + code + ")");
  }
  return f;
}

}  // namespace

void ensure_targets(const GlApi& gl, RenderTargets& targets, int w, int h, int factor, int samples, bool with_ids) {
  if (targets.width == w && targets.height == h && targets.factor == factor && targets.samples == samples &&
      targets.with_ids == with_ids) {
    return;
  }
  targets = RenderTargets{};
  RenderTargets t;
  t.width = w;
  t.height = h;
  t.factor = factor;
  t.samples = samples;
  const int W = w * factor, H = h * factor;
  t.color = texture(gl, GL_RGBA8, W, H, GL_RGBA, GL_UNSIGNED_BYTE);
  t.opaque_depth = texture(gl, GL_DEPTH_COMPONENT32F, W, H, GL_DEPTH_COMPONENT, GL_FLOAT);
  t.fbo_opaque = framebuffer(gl, &t.color, &t.opaque_depth, "opaque");
  t.fbo_color = framebuffer(gl, &t.color, nullptr, "colour");
  t.with_ids = with_ids;
  if (with_ids) {
    t.ids_color = texture(gl, GL_RGBA8, W, H, GL_RGBA, GL_UNSIGNED_BYTE);
    t.ids_depth = texture(gl, GL_DEPTH_COMPONENT32F, W, H, GL_DEPTH_COMPONENT, GL_FLOAT);
    t.fbo_ids = framebuffer(gl, &t.ids_color, &t.ids_depth, "object-id");
  }
  targets = std::move(t);
}

void ensure_multisampled(const GlApi& gl, RenderTargets& t, int w, int h) {
  if (t.fbo_msaa && t.msaa_width >= w && t.msaa_height >= h) return;
  GLint max_samples = 0;
  gl.GetIntegerv(GL_MAX_SAMPLES, &max_samples);
  if (t.samples > max_samples) {
    throw RenderError("multisampling " + std::to_string(t.samples) + "x is not offered by " +
                      reinterpret_cast<const char*>(gl.GetString(GL_RENDERER)) + " (at most " +
                      std::to_string(max_samples) + ")");
  }
  const int W = std::max(w, t.msaa_width), H = std::max(h, t.msaa_height);
  t.fbo_msaa = GlObject{};
  t.msaa_color = multisampled_texture(gl, t.samples, GL_RGBA8, W, H);
  t.msaa_depth = multisampled_texture(gl, t.samples, GL_DEPTH_COMPONENT32F, W, H);
  GlObject fbo = make_framebuffer(gl);
  gl.BindFramebuffer(GL_FRAMEBUFFER, fbo.id());
  gl.FramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D_MULTISAMPLE, t.msaa_color.id(), 0);
  gl.FramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D_MULTISAMPLE, t.msaa_depth.id(), 0);
  if (gl.CheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
    throw RenderError("the multisampled framebuffer is incomplete (" + std::to_string(W) + "x" + std::to_string(H) +
                      ", " + std::to_string(t.samples) + " samples)");
  }
  t.fbo_msaa = std::move(fbo);
  t.msaa_width = W;
  t.msaa_height = H;
}

void ensure_peeling(const GlApi& gl, RenderTargets& t) {
  if (t.fbo_peel[1]) return;
  const int W = t.width * t.factor, H = t.height * t.factor;
  for (int i = 0; i < 2; ++i) {
    t.peel_depth[i] = texture(gl, GL_DEPTH_COMPONENT32F, W, H, GL_DEPTH_COMPONENT, GL_FLOAT);
    t.fbo_peel[i] = framebuffer(gl, &t.color, &t.peel_depth[i], "peel");
  }
}

void ensure_nearest(const GlApi& gl, RenderTargets& t) {
  if (t.fbo_nearest) return;
  const int W = t.width * t.factor, H = t.height * t.factor;
  t.nearest_depth = texture(gl, GL_DEPTH_COMPONENT32F, W, H, GL_DEPTH_COMPONENT, GL_FLOAT);
  t.fbo_nearest = framebuffer(gl, &t.color, &t.nearest_depth, "nearest");
}

void ensure_once_depth(const GlApi& gl, RenderTargets& t) {
  if (t.fbo_once) return;
  const int W = t.width * t.factor, H = t.height * t.factor;
  t.once_id = texture(gl, GL_RGBA8, W, H, GL_RGBA, GL_UNSIGNED_BYTE);
  t.once_depth = texture(gl, GL_DEPTH_COMPONENT32F, W, H, GL_DEPTH_COMPONENT, GL_FLOAT);
  t.fbo_once = framebuffer(gl, &t.once_id, &t.once_depth, "once");
}

void ensure_decided_depth(const GlApi& gl, RenderTargets& t) {
  if (t.fbo_decided) return;
  t.decided_depth = texture(gl, GL_DEPTH_COMPONENT32F, t.width * t.factor, t.height * t.factor, GL_DEPTH_COMPONENT, GL_FLOAT);
  t.fbo_decided = framebuffer(gl, &t.color, &t.decided_depth, "decided depth");
}

void ensure_downsampled(const GlApi& gl, RenderTargets& t) {
  if (t.fbo_final) return;
  t.final_color = texture(gl, GL_RGBA8, t.width, t.height, GL_RGBA, GL_UNSIGNED_BYTE);
  t.fbo_final = framebuffer(gl, &t.final_color, nullptr, "final");
}

void ensure_ink_scratch(const GlApi& gl, RenderTargets& t) {
  if (t.fbo_ink_scratch) return;
  t.ink_scratch = texture(gl, GL_RGBA8, t.width * t.factor, t.height * t.factor, GL_RGBA, GL_UNSIGNED_BYTE);
  t.fbo_ink_scratch = framebuffer(gl, &t.ink_scratch, nullptr, "ink scratch");
}

}  // namespace geofig::render
