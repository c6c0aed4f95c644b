#include "render/renderer.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <limits>

#include "draw/tessellate.h"
#include "render/gl_object.h"
#include "render/ink_builder.h"
#include "render/label_compositor.h"
#include "render/mesh_outline.h"
#include "render/program.h"
#include "render/shader_sources.h"

namespace geofig::render {

using draw::Vec3;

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
  if (w > kMaxTargetSize || h > kMaxTargetSize) {
    return "image size " + std::to_string(list.width_px) + "x" + std::to_string(list.height_px) +
           " with supersampling " + std::to_string(s.supersample) + " needs a " + std::to_string(w) + "x" +
           std::to_string(h) + " target, over llvmpipe's limit of " + std::to_string(kMaxTargetSize);
  }
  if (s.max_layers < 1) return "max_layers must be at least 1";
  if (!(list.dpi > 0 && list.dpi <= 4800)) return "dpi " + std::to_string(list.dpi) + " is out of range (0 to 4800]";
  return std::nullopt;
}

namespace {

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
  int shading;  // 0 unlit, 1 flat, 2 lit
  bool convex;
  int object_id;
};

// A rectangle of target pixels, top-down, half-open; empty when x1 <= x0.
struct PixelRect {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  bool empty() const { return x1 <= x0 || y1 <= y0; }
  void add(const PixelRect& o) {
    if (o.empty()) return;
    if (empty()) { *this = o; return; }
    x0 = std::min(x0, o.x0); y0 = std::min(y0, o.y0); x1 = std::max(x1, o.x1); y1 = std::max(y1, o.y1);
  }
  bool overlaps(const PixelRect& o) const {
    return !empty() && !o.empty() && x0 < o.x1 && o.x0 < x1 && y0 < o.y1 && o.y0 < y1;
  }
  PixelRect clipped(const draw::Viewport& v) const {
    PixelRect r{std::max(x0, v.x), std::max(y0, v.y), std::min(x1, v.x + v.width), std::min(y1, v.y + v.height)};
    return r;
  }
};

// The supersampled target and its companions, kept while the size stays.
struct Targets {
  int width = 0, height = 0, factor = 0, samples = 0;
  GlObject msaa_color, msaa_depth, fbo_msaa;  // opaque surfaces, multisampled
  int msaa_width = 0, msaa_height = 0;        // as large as the largest opaque rectangle so far
  GlObject color, opaque_depth, peel_depth[2], final_color;
  GlObject fbo_opaque, fbo_color, fbo_peel[2], fbo_final;
  bool with_ids = false;
  GlObject ids_color, ids_depth, fbo_ids;  // the object-id pass
};

GlObject renderbuffer(const GlApi& gl, int samples, GLenum format, int w, int h) {
  GlObject rb = make_renderbuffer(gl);
  gl.BindRenderbuffer(GL_RENDERBUFFER, rb.id());
  gl.RenderbufferStorageMultisample(GL_RENDERBUFFER, samples, format, w, h);
  return rb;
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
    // llvmpipe reports an over-sized target this way, with no GL error (PLATFORM.md).
    char code[16];
    std::snprintf(code, sizeof code, "0x%04x", status);
    throw RenderError(std::string("the ") + what + " framebuffer is incomplete (status " + code + ")");
  }
  return f;
}

}  // namespace

struct Renderer::Resources {
  const GlApi& gl;
  Program mesh, ink, downsample;
  GlObject mesh_vao, mesh_vbo, mesh_ibo, ink_vao, ink_vbo, empty_vao, query;
  Targets targets;

  explicit Resources(const GlApi& g)
      : gl(g),
        mesh(g, "mesh", shader_sources::mesh_vert, shader_sources::mesh_frag, shader_sources::common_glsl),
        ink(g, "ink", shader_sources::ink_vert, shader_sources::ink_frag, shader_sources::common_glsl),
        downsample(g, "downsample", shader_sources::fullscreen_vert, shader_sources::downsample_frag),
        mesh_vao(make_vertex_array(g)), mesh_vbo(make_buffer(g)), mesh_ibo(make_buffer(g)),
        ink_vao(make_vertex_array(g)), ink_vbo(make_buffer(g)), empty_vao(make_vertex_array(g)),
        query(make_query(g)) {
    gl.BindVertexArray(mesh_vao.id());
    gl.BindBuffer(GL_ARRAY_BUFFER, mesh_vbo.id());
    gl.BindBuffer(GL_ELEMENT_ARRAY_BUFFER, mesh_ibo.id());
    gl.EnableVertexAttribArray(0);
    gl.VertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(MeshVertex), reinterpret_cast<void*>(0));
    gl.EnableVertexAttribArray(1);
    gl.VertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, sizeof(MeshVertex), reinterpret_cast<void*>(12));
    gl.BindVertexArray(ink_vao.id());
    gl.BindBuffer(GL_ARRAY_BUFFER, ink_vbo.id());
    const int sizes[6] = {3, 4, 4, 4, 4, 4};
    size_t offset = 0;
    for (GLuint i = 0; i < 6; ++i) {
      gl.EnableVertexAttribArray(i);
      gl.VertexAttribPointer(i, sizes[i], GL_FLOAT, GL_FALSE, sizeof(InkVertex), reinterpret_cast<void*>(offset));
      offset += size_t(sizes[i]) * sizeof(float);
    }
    gl.BindVertexArray(0);
  }

  // The targets every figure draws into, at this size. Those that only some
  // figures need (multisampling for opaque surfaces, the peel depths for
  // translucent ones, the final colour for supersampling) are made on first
  // use: llvmpipe clears every new buffer, and the first touch of fresh memory
  // is the largest cost of a one-figure process (PLATFORM.md, "Costs"); W3,
  // with no opaque surface, is spared 60 MB of multisampled buffers.
  void ensure_targets(int w, int h, int factor, int samples, bool with_ids) {
    if (targets.width == w && targets.height == h && targets.factor == factor && targets.samples == samples &&
        targets.with_ids == with_ids) {
      return;
    }
    targets = Targets{};
    Targets t;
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

  // Multisampled colour and depth for a rectangle of w x h pixels: only the
  // opaque surfaces' screen rectangle is drawn multisampled, so a figure
  // whose surfaces fill a third of it clears a third of the memory. Grown,
  // never shrunk, so the frames of an animation reuse one.
  void ensure_multisampled(int w, int h) {
    Targets& t = targets;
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
    t.msaa_color = renderbuffer(gl, t.samples, GL_RGBA8, W, H);
    t.msaa_depth = renderbuffer(gl, t.samples, GL_DEPTH_COMPONENT32F, W, H);
    GlObject fbo = make_framebuffer(gl);
    gl.BindFramebuffer(GL_FRAMEBUFFER, fbo.id());
    gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, t.msaa_color.id());
    gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, t.msaa_depth.id());
    if (gl.CheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
      throw RenderError("the multisampled framebuffer is incomplete (" + std::to_string(W) + "x" +
                        std::to_string(H) + ", " + std::to_string(t.samples) + " samples)");
    }
    t.fbo_msaa = std::move(fbo);
    t.msaa_width = W;
    t.msaa_height = H;
  }

  void ensure_peeling() {
    Targets& t = targets;
    if (t.fbo_peel[1]) return;
    const int W = t.width * t.factor, H = t.height * t.factor;
    for (int i = 0; i < 2; ++i) {
      t.peel_depth[i] = texture(gl, GL_DEPTH_COMPONENT32F, W, H, GL_DEPTH_COMPONENT, GL_FLOAT);
      t.fbo_peel[i] = framebuffer(gl, &t.color, &t.peel_depth[i], "peel");
    }
  }

  void ensure_downsampled() {
    Targets& t = targets;
    if (t.fbo_final) return;
    t.final_color = texture(gl, GL_RGBA8, t.width, t.height, GL_RGBA, GL_UNSIGNED_BYTE);
    t.fbo_final = framebuffer(gl, &t.final_color, nullptr, "final");
  }
};

Renderer::Renderer(Backend backend, RenderSettings settings, bool allow_gpu)
    : context_(create_context(backend, allow_gpu)), settings_(settings) {
  resources_ = std::make_unique<Resources>(context_->gl());
}

Renderer::~Renderer() { resources_.reset(); }

namespace {

// Everything a panel draws, prepared on the CPU.
struct PanelWork {
  std::vector<MeshVertex> mesh_vertices;
  std::vector<uint32_t> mesh_indices;
  std::vector<MeshDraw> opaque, translucent;
  std::vector<PixelRect> translucent_rects;  // on screen, one per translucent draw
  PixelRect opaque_rect;                     // on screen, all opaque draws
  std::vector<InkVertex> ink;
  double near = 0.1, far = 100;
};

// The pixels a mesh can cover: its projected vertices' bounds, grown by two
// pixels for anti-aliasing; the whole viewport when it reaches behind the eye.
PixelRect screen_rect(const draw::Mesh& m, const draw::ViewTransform& vt) {
  double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
  for (const Vec3& p : m.positions) {
    const draw::Vec4 c = vt.world_to_clip * draw::Vec4(p.x(), p.y(), p.z(), 1.0);
    if (c.w() <= 1e-9) {
      const auto& v = vt.viewport;
      return PixelRect{v.x, v.y, v.x + v.width, v.y + v.height};
    }
    const Vec3 q = vt.clip_to_pixel(c);
    x0 = std::min(x0, q.x()); y0 = std::min(y0, q.y()); x1 = std::max(x1, q.x()); y1 = std::max(y1, q.y());
  }
  const auto clampi = [](double v) { return int(std::clamp(v, -1e8, 1e8)); };
  return PixelRect{clampi(std::floor(x0)) - 2, clampi(std::floor(y0)) - 2, clampi(std::ceil(x1)) + 2,
                   clampi(std::ceil(y1)) + 2}.clipped(vt.viewport);
}

void add_mesh(PanelWork& w, const draw::Mesh& m, const draw::ViewTransform& vt) {
  if (m.indices.empty()) return;
  MeshDraw d;
  d.object_id = m.object_id;
  d.index_count = GLsizei(m.indices.size());
  d.index_offset = w.mesh_indices.size();
  d.base_vertex = GLint(w.mesh_vertices.size());
  d.color = m.color;
  const bool has_normals = m.normals.size() == m.positions.size();
  d.shading = m.shading == draw::Shading::unlit ? 0 : (m.shading == draw::Shading::flat || !has_normals ? 1 : 2);
  for (size_t i = 0; i < m.positions.size(); ++i) {
    const Vec3& p = m.positions[i];
    const Vec3 n = has_normals ? m.normals[i] : Vec3::UnitZ();
    w.mesh_vertices.push_back({{float(p.x()), float(p.y()), float(p.z())}, {float(n.x()), float(n.y()), float(n.z())}});
  }
  w.mesh_indices.insert(w.mesh_indices.end(), m.indices.begin(), m.indices.end());
  d.convex = m.convex;
  const PixelRect rect = screen_rect(m, vt);
  if (m.color.a < 1.0f) {
    w.translucent.push_back(d);
    w.translucent_rects.push_back(rect);
  } else {
    w.opaque.push_back(d);
    w.opaque_rect.add(rect);
  }
}

// The depth range that holds the whole panel, so depth precision is spent
// where the figure is.
void fit_depth_range(PanelWork& w, const draw::Panel& p) {
  const draw::Camera& c = p.camera;
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  auto see = [&](const Vec3& q) {
    const double d = draw::view_depth(c, q);
    lo = std::min(lo, d);
    hi = std::max(hi, d);
  };
  for (const auto& m : p.meshes) for (const auto& q : m.positions) see(q);
  for (const auto& l : p.polylines) for (const auto& q : l.points) see(q);
  for (const auto& a : p.arrows) { see(a.from); see(a.to); }
  for (const auto& q : p.points) see(q.position);
  if (!(hi >= lo)) { lo = 1; hi = 10; }
  const double span = std::max(hi - lo, 1e-6 * std::max(1.0, std::abs(hi)));
  if (c.near > 0 && c.far > c.near) {
    w.near = c.near;
    w.far = c.far;
  } else if (c.projection == draw::Projection::perspective) {
    // Room in front for the ink's depth bias (up to a few percent of its depth).
    w.far = hi + 0.05 * span + 1e-6;
    w.near = std::max(std::min(lo - 0.05 * span, 0.9 * lo), w.far * 1e-4);
  } else {
    w.near = std::min(lo - 0.05 * span, 0.9 * lo) - 1e-3;
    w.far = hi + 0.05 * span + 1e-3;
  }
}

// A cone arrow: cylinder shaft and cone head, tip exactly at `to`.
void add_cone_arrow(PanelWork& w, const draw::Arrow& a, const draw::ViewTransform& vt_1x,
                    const draw::ViewTransform& vt_hi, const draw::Camera& cam, double px_per_pt_1x) {
  const Vec3 d = a.to - a.from;
  const double len = d.norm();
  if (len < 1e-12) return;
  double shaft_r = 0.5 * a.shaft_width_pt, head_len = a.head_length_pt, head_r = 0.5 * a.head_width_pt;
  if (!a.world_units) {
    const double to_world = px_per_pt_1x / vt_1x.pixels_per_unit_at(cam, a.to);
    shaft_r *= to_world;
    head_len *= to_world;
    head_r *= to_world;
  }
  head_len = std::min(head_len, 0.6 * len);
  const Vec3 dir = d / len, base = a.to - dir * head_len;
  const int segs = draw::segments_for_radius(head_r * vt_1x.pixels_per_unit_at(cam, a.to));
  draw::Mesh m = draw::cylinder(a.from, base + dir * (0.1 * head_len), shaft_r, std::max(12, segs / 2), true);
  draw::append(m, draw::cone(base, a.to, head_r, segs, true));
  m.color = a.color;
  m.shading = draw::Shading::lit;
  m.object_id = a.object_id;
  add_mesh(w, m, vt_hi);
}

Eigen::Matrix4f to_float(const draw::Mat4& m) { return m.cast<float>(); }

// Phase timings for profiling (GEOFIG_PROFILE=1); a no-op otherwise.
class PhaseTimer {
 public:
  PhaseTimer(const GlApi& gl, std::vector<std::pair<std::string, double>>& out)
      : gl_(gl), out_(out), on_(std::getenv("GEOFIG_PROFILE") != nullptr), last_(std::chrono::steady_clock::now()) {}
  void mark(const char* phase) {
    if (!on_) return;
    gl_.Finish();
    const auto now = std::chrono::steady_clock::now();
    out_.emplace_back(phase, std::chrono::duration<double, std::milli>(now - last_).count());
    last_ = now;
  }

 private:
  const GlApi& gl_;
  std::vector<std::pair<std::string, double>>& out_;
  bool on_;
  std::chrono::steady_clock::time_point last_;
};

}  // namespace

RenderResult Renderer::render(const draw::DrawList& list) {
  if (auto why = check_limits(list, settings_)) throw RenderError(*why);
  Resources& r = *resources_;
  const GlApi& gl = r.gl;
  const int S = settings_.supersample;
  r.ensure_targets(list.width_px, list.height_px, S, settings_.msaa, settings_.object_ids);
  if (settings_.object_ids) {
    gl.BindFramebuffer(GL_FRAMEBUFFER, r.targets.fbo_ids.id());
    gl.Disable(GL_SCISSOR_TEST);
    gl.ClearColor(0, 0, 0, 0);
    gl.Clear(GL_COLOR_BUFFER_BIT);
  }
  Targets& t = r.targets;
  const int W = t.width * S, H = t.height * S;
  RenderResult result;
  PhaseTimer timer(gl, result.timings);

  gl.Disable(GL_DITHER);
  gl.Disable(GL_FRAMEBUFFER_SRGB);
  gl.Disable(GL_CULL_FACE);
  gl.BindFramebuffer(GL_FRAMEBUFFER, t.fbo_opaque.id());
  gl.Viewport(0, 0, W, H);
  gl.Disable(GL_SCISSOR_TEST);
  gl.ColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  gl.ClearColor(list.background.r, list.background.g, list.background.b, 1.0f);
  gl.Clear(GL_COLOR_BUFFER_BIT);
  timer.mark("clear");

  const double px_per_pt_1x = draw::points_to_pixels(1.0, list.dpi);
  for (const draw::Panel& panel : list.panels) {
    const draw::Viewport vp = panel.viewport;
    const draw::Viewport vp_hi{vp.x * S, vp.y * S, vp.width * S, vp.height * S};
    if (vp.width <= 0 || vp.height <= 0) continue;
    PanelWork work;
    fit_depth_range(work, panel);
    const draw::ViewTransform vt_hi = draw::make_view_transform(panel.camera, vp_hi, work.near, work.far);
    const draw::ViewTransform vt_1x = draw::make_view_transform(panel.camera, vp, work.near, work.far);

    for (const auto& m : panel.meshes) add_mesh(work, m, vt_hi);
    for (const auto& a : panel.arrows) {
      if (a.head == draw::ArrowHead::cone) add_cone_arrow(work, a, vt_1x, vt_hi, panel.camera, px_per_pt_1x);
    }
    InkBuilder ink(vt_hi, px_per_pt_1x * S);
    for (const auto& m : panel.meshes) {
      if (!m.outline) continue;
      for (auto& pts : mesh_outline(m, panel.camera)) {
        draw::Polyline l;
        l.points = std::move(pts);
        l.width_pt = m.outline_width_pt;
        l.color = m.outline_color;
        l.hidden = m.outline_hidden;
        l.object_id = m.object_id;
        ink.polyline(l);
      }
    }
    for (const auto& l : panel.polylines) ink.polyline(l);
    for (const auto& a : panel.arrows) {
      if (a.head == draw::ArrowHead::flat) ink.flat_arrow(a);
    }
    for (const auto& p : panel.points) ink.point(p);
    work.ink = ink.sorted_vertices();

    // Upload this panel's geometry.
    gl.BindVertexArray(r.mesh_vao.id());
    gl.BindBuffer(GL_ARRAY_BUFFER, r.mesh_vbo.id());  // not VAO state: bind the buffer meant
    gl.BufferData(GL_ARRAY_BUFFER, GLsizeiptr(work.mesh_vertices.size() * sizeof(MeshVertex)),
                  work.mesh_vertices.data(), GL_STREAM_DRAW);
    gl.BufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(work.mesh_indices.size() * sizeof(uint32_t)),
                  work.mesh_indices.data(), GL_STREAM_DRAW);
    gl.BindVertexArray(r.ink_vao.id());
    gl.BindBuffer(GL_ARRAY_BUFFER, r.ink_vbo.id());
    gl.BufferData(GL_ARRAY_BUFFER, GLsizeiptr(work.ink.size() * sizeof(InkVertex)), work.ink.data(), GL_STREAM_DRAW);
    timer.mark("prepare");

    gl.Enable(GL_SCISSOR_TEST);
    // GL's window origin is bottom-left; the viewport rectangles are top-down.
    const int gl_y = H - vp_hi.y - vp_hi.height;
    gl.Scissor(vp_hi.x, gl_y, vp_hi.width, vp_hi.height);
    gl.Viewport(vp_hi.x, gl_y, vp_hi.width, vp_hi.height);

    const Eigen::Matrix4f clip = to_float(vt_hi.world_to_clip);
    const draw::Camera& cam = panel.camera;
    const Vec3 back = (cam.eye - cam.target).normalized();
    const Vec3 right = cam.up.cross(back).normalized();
    const Vec3 up = back.cross(right);
    const Vec3 key = (back + 0.55 * up - 0.35 * right).normalized();
    const Vec3 fill = (back - 0.25 * up + 0.6 * right).normalized();

    auto setup_mesh_program = [&](int peel, int first_layer, GLuint prev_depth, int depth_only = 0, int face = 0) {
      r.mesh.use();
      r.mesh.set_matrix("u_world_to_clip", clip.data());
      r.mesh.set("u_eye", float(cam.eye.x()), float(cam.eye.y()), float(cam.eye.z()));
      r.mesh.set("u_key_dir", float(key.x()), float(key.y()), float(key.z()));
      r.mesh.set("u_fill_dir", float(fill.x()), float(fill.y()), float(fill.z()));
      r.mesh.set("u_peel", peel);
      r.mesh.set("u_first_layer", first_layer);
      r.mesh.set("u_depth_only", depth_only);
      r.mesh.set("u_face", face);
      r.mesh.set("u_id_mode", 0);
      r.mesh.set("u_opaque_depth", 0);
      r.mesh.set("u_prev_depth", 1);
      gl.ActiveTexture(GL_TEXTURE0);
      gl.BindTexture(GL_TEXTURE_2D, t.opaque_depth.id());
      gl.ActiveTexture(GL_TEXTURE1);
      gl.BindTexture(GL_TEXTURE_2D, prev_depth);
    };
    auto draw_meshes = [&](const std::vector<MeshDraw>& draws) {
      gl.BindVertexArray(r.mesh_vao.id());
      for (const MeshDraw& d : draws) {
        const uint32_t id = uint32_t(d.object_id);
        r.mesh.set("u_id", float(id & 255u) / 255.0f, float((id >> 8) & 255u) / 255.0f,
                   float((id >> 16) & 255u) / 255.0f, 1.0f);
        r.mesh.set("u_color", d.color.r, d.color.g, d.color.b, d.color.a);
        r.mesh.set("u_shading", d.shading);
        gl.DrawElementsBaseVertex(GL_TRIANGLES, d.index_count, GL_UNSIGNED_INT,
                                  reinterpret_cast<void*>(d.index_offset * sizeof(uint32_t)), d.base_vertex);
      }
    };
    auto draw_ink = [&](int pass, GLuint prev_depth, GLuint layer_depth, int id_mode = 0) {
      if (work.ink.empty()) return;
      r.ink.use();
      r.ink.set("u_id_mode", id_mode);
      r.ink.set("u_viewport", float(vp_hi.x), float(vp_hi.y), float(vp_hi.width), float(vp_hi.height));
      r.ink.set("u_pass", pass);
      r.ink.set("u_near", float(work.near));
      r.ink.set("u_far", float(work.far));
      r.ink.set("u_ortho", cam.projection == draw::Projection::orthographic ? 1 : 0);
      const float dash_on = float(2.4 * px_per_pt_1x * S), dash_off = float(1.8 * px_per_pt_1x * S);
      r.ink.set("u_hidden_dash", dash_on, dash_off, 0.0f, 0.0f);
      r.ink.set("u_hidden_fade", 0.3f);
      r.ink.set("u_paper", list.background.r, list.background.g, list.background.b);
      r.ink.set("u_opaque_depth", 0);
      r.ink.set("u_prev_depth", 1);
      r.ink.set("u_prev_is_opaque", prev_depth == t.opaque_depth.id() ? 1 : 0);
      r.ink.set("u_layer_depth", 2);
      gl.ActiveTexture(GL_TEXTURE0);
      gl.BindTexture(GL_TEXTURE_2D, t.opaque_depth.id());
      gl.ActiveTexture(GL_TEXTURE1);
      gl.BindTexture(GL_TEXTURE_2D, prev_depth);
      gl.ActiveTexture(GL_TEXTURE2);
      gl.BindTexture(GL_TEXTURE_2D, layer_depth);
      gl.BindVertexArray(r.ink_vao.id());
      gl.DrawArrays(GL_TRIANGLES, 0, GLsizei(work.ink.size()));
    };

    // 1. Opaque surfaces, multisampled, then resolved into the colour and
    //    depth the later passes read (depth takes one sample per pixel).
    // Outside the opaque meshes' screen rectangle the panel is paper at depth 1,
    // so the costly multisampled target is cleared, drawn and resolved only there.
    gl.BindFramebuffer(GL_FRAMEBUFFER, t.fbo_opaque.id());
    gl.ClearDepth(1.0);
    gl.Clear(GL_DEPTH_BUFFER_BIT);
    gl.Enable(GL_DEPTH_TEST);
    gl.DepthFunc(GL_LESS);
    gl.DepthMask(GL_TRUE);
    gl.Disable(GL_BLEND);
    const PixelRect orect = work.opaque_rect.clipped(vp_hi);
    const bool msaa = settings_.msaa > 1 && !orect.empty();
    const int ox0 = orect.x0, ox1 = orect.x1, oy0 = H - orect.y1, oy1 = H - orect.y0;  // GL window coordinates
    const int ow = ox1 - ox0, oh = oy1 - oy0;
    if (msaa) {
      // The multisampled target holds the rectangle alone, at its own origin:
      // the viewport moves by the rectangle's corner, a whole number of pixels.
      r.ensure_multisampled(ow, oh);
      gl.BindFramebuffer(GL_FRAMEBUFFER, t.fbo_msaa.id());
      gl.Viewport(vp_hi.x - ox0, gl_y - oy0, vp_hi.width, vp_hi.height);
      gl.Scissor(0, 0, ow, oh);
      gl.ClearColor(list.background.r, list.background.g, list.background.b, 1.0f);
      gl.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    }
    setup_mesh_program(0, 1, 0);  // u_prev_depth is not read in these passes
    draw_meshes(work.opaque);
    if (msaa) {
      gl.BindFramebuffer(GL_READ_FRAMEBUFFER, t.fbo_msaa.id());
      gl.BindFramebuffer(GL_DRAW_FRAMEBUFFER, t.fbo_opaque.id());
      gl.Scissor(ox0, oy0, ow, oh);  // the scissor clips a blit's destination too
      gl.BlitFramebuffer(0, 0, ow, oh, ox0, oy0, ox1, oy1, GL_COLOR_BUFFER_BIT, GL_NEAREST);
      gl.BlitFramebuffer(0, 0, ow, oh, ox0, oy0, ox1, oy1, GL_DEPTH_BUFFER_BIT, GL_NEAREST);
      gl.BindFramebuffer(GL_FRAMEBUFFER, t.fbo_opaque.id());
      gl.Viewport(vp_hi.x, gl_y, vp_hi.width, vp_hi.height);
      gl.Scissor(vp_hi.x, gl_y, vp_hi.width, vp_hi.height);
    }
    timer.mark("opaque");

    // 2. Ink hidden behind opaque surfaces, in its hidden style.
    gl.BindFramebuffer(GL_FRAMEBUFFER, t.fbo_color.id());
    gl.Disable(GL_DEPTH_TEST);
    gl.Enable(GL_BLEND);
    gl.BlendEquation(GL_FUNC_ADD);
    gl.BlendFuncSeparate(GL_ONE, GL_ONE_MINUS_SRC_ALPHA, GL_ZERO, GL_ONE);
    if (!work.opaque.empty()) draw_ink(0, t.opaque_depth.id(), t.opaque_depth.id());
    timer.mark("hidden ink");

    // 3. Translucent layers peeled back to front; before each layer, the ink
    //    lying between it and the layer behind, so ink shows through it.
    GLuint prev = t.opaque_depth.id();
    if (!work.translucent.empty()) r.ensure_peeling();
    // One layer: its depth (the `pick` fragment of each pixel among those the
    // mesh program lets through), the ink behind it, then its colour over that.
    auto peel_layer = [&](int cur, double clear, GLenum pick, int first, int face) -> bool {
      gl.BindFramebuffer(GL_FRAMEBUFFER, t.fbo_peel[cur].id());
      gl.Enable(GL_DEPTH_TEST);
      gl.ColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
      gl.DepthMask(GL_TRUE);
      gl.ClearDepth(clear);
      gl.Clear(GL_DEPTH_BUFFER_BIT);
      gl.DepthFunc(pick);
      gl.Disable(GL_BLEND);
      gl.BeginQuery(GL_ANY_SAMPLES_PASSED, r.query.id());
      setup_mesh_program(1, first, prev, 1, face);
      draw_meshes(work.translucent);
      gl.EndQuery(GL_ANY_SAMPLES_PASSED);
      GLuint any = 0;
      gl.GetQueryObjectuiv(r.query.id(), GL_QUERY_RESULT, &any);
      gl.ColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
      if (!any) return false;
      gl.Enable(GL_BLEND);
      gl.BlendFuncSeparate(GL_ONE, GL_ONE_MINUS_SRC_ALPHA, GL_ZERO, GL_ONE);
      gl.BindFramebuffer(GL_FRAMEBUFFER, t.fbo_color.id());
      gl.Disable(GL_DEPTH_TEST);
      draw_ink(1, prev, t.peel_depth[cur].id());
      gl.BindFramebuffer(GL_FRAMEBUFFER, t.fbo_peel[cur].id());
      gl.Enable(GL_DEPTH_TEST);
      gl.DepthMask(GL_FALSE);
      gl.DepthFunc(GL_EQUAL);
      setup_mesh_program(1, first, prev, 0, face);
      draw_meshes(work.translucent);
      prev = t.peel_depth[cur].id();
      return true;
    };
    // When every translucent mesh bounds a convex body and no two overlap on
    // screen, each pixel sees at most one face turned away and one turned
    // towards the eye, in that order: two layers, chosen by facing, are exact.
    bool two_layers = !work.translucent.empty();
    for (size_t i = 0; i < work.translucent.size() && two_layers; ++i) {
      two_layers = work.translucent[i].convex;
      for (size_t j = 0; j < i && two_layers; ++j) {
        two_layers = !work.translucent_rects[i].overlaps(work.translucent_rects[j]);
      }
    }
    int layer = 0;
    if (two_layers) {
      // Back faces: cleared to 1 so that where there is none, no ink lies behind one.
      peel_layer(0, 1.0, GL_LESS, 1, 1);
      // Front faces: cleared to 0, so that where there is none, the rest of the ink comes here.
      peel_layer(1, 0.0, GL_GREATER, 1, 2);
    } else {
      for (; !work.translucent.empty() && layer < settings_.max_layers; ++layer) {
        if (!peel_layer(layer % 2, 0.0, GL_GREATER, layer == 0 ? 1 : 0, 0)) break;
      }
    }
    timer.mark("translucent layers");
    if (layer == settings_.max_layers) {
      result.warnings.push_back("depth peeling stopped at " + std::to_string(layer) +
                                " layers; some overlapping translucent parts are missing");
    }
    // 4. The ink in front of every translucent layer, and ink drawn on top.
    gl.BindFramebuffer(GL_FRAMEBUFFER, t.fbo_color.id());
    gl.Disable(GL_DEPTH_TEST);
    gl.Enable(GL_BLEND);
    gl.BlendFuncSeparate(GL_ONE, GL_ONE_MINUS_SRC_ALPHA, GL_ZERO, GL_ONE);
    draw_ink(2, prev, prev);
    gl.DepthMask(GL_TRUE);
    timer.mark("front ink");

    // The object-id pass: which object is in front at each pixel.
    if (settings_.object_ids) {
      gl.BindFramebuffer(GL_FRAMEBUFFER, t.fbo_ids.id());
      gl.Disable(GL_BLEND);
      gl.Enable(GL_DEPTH_TEST);
      gl.DepthFunc(GL_LESS);
      gl.DepthMask(GL_TRUE);
      gl.ClearDepth(1.0);
      gl.Clear(GL_DEPTH_BUFFER_BIT);
      setup_mesh_program(0, 1, 0);  // u_prev_depth is not read in these passes
      r.mesh.set("u_id_mode", 1);
      draw_meshes(work.opaque);
      draw_meshes(work.translucent);
      gl.Disable(GL_DEPTH_TEST);
      if (!work.opaque.empty()) draw_ink(0, t.opaque_depth.id(), t.opaque_depth.id(), 1);
      draw_ink(2, t.opaque_depth.id(), t.opaque_depth.id(), 1);
      timer.mark("object ids");
    }
    gl.Disable(GL_DEPTH_TEST);
    gl.Disable(GL_BLEND);
  }

  // Downsample in linear light to the final size (when supersampling), and read it back.
  gl.Disable(GL_SCISSOR_TEST);
  if (S > 1) {
    r.ensure_downsampled();
    gl.BindFramebuffer(GL_FRAMEBUFFER, t.fbo_final.id());
    gl.Viewport(0, 0, t.width, t.height);
    r.downsample.use();
    r.downsample.set("u_source", 0);
    r.downsample.set("u_factor", S);
    gl.ActiveTexture(GL_TEXTURE0);
    gl.BindTexture(GL_TEXTURE_2D, t.color.id());
    gl.BindVertexArray(r.empty_vao.id());
    gl.DrawArrays(GL_TRIANGLES, 0, 3);
    timer.mark("downsample");
  } else {
    gl.BindFramebuffer(GL_FRAMEBUFFER, t.fbo_color.id());
  }

  Image& img = result.image;
  img.width = t.width;
  img.height = t.height;
  img.rgba.resize(size_t(t.width) * size_t(t.height) * 4);
  gl.PixelStorei(GL_PACK_ALIGNMENT, 1);
  gl.ReadPixels(0, 0, t.width, t.height, GL_RGBA, GL_UNSIGNED_BYTE, img.rgba.data());
  if (const GLenum e = gl.GetError(); e != GL_NO_ERROR) {
    char code[16];
    std::snprintf(code, sizeof code, "0x%04x", e);
    throw RenderError(std::string("OpenGL error ") + code + " while rendering");
  }
  timer.mark("read back");
  // GL rows are bottom-up; PNG rows top-down.
  const size_t row = size_t(t.width) * 4;
  std::vector<uint8_t> tmp(row);
  for (int y = 0; y < t.height / 2; ++y) {
    uint8_t* a = &img.rgba[size_t(y) * row];
    uint8_t* b = &img.rgba[size_t(t.height - 1 - y) * row];
    std::copy(a, a + row, tmp.data());
    std::copy(b, b + row, a);
    std::copy(tmp.data(), tmp.data() + row, b);
  }

  if (settings_.object_ids) {
    // One id per final pixel: the supersample at the centre of its block.
    std::vector<uint8_t> raw(size_t(W) * size_t(H) * 4);
    gl.BindFramebuffer(GL_FRAMEBUFFER, t.fbo_ids.id());
    gl.ReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE, raw.data());
    result.object_ids.assign(size_t(t.width) * size_t(t.height), 0);
    for (int y = 0; y < t.height; ++y) {
      const int sy = H - 1 - (y * S + S / 2);
      for (int x = 0; x < t.width; ++x) {
        const uint8_t* p = &raw[(size_t(sy) * size_t(W) + size_t(x * S + S / 2)) * 4];
        result.object_ids[size_t(y) * size_t(t.width) + size_t(x)] = uint32_t(p[0]) | uint32_t(p[1]) << 8 | uint32_t(p[2]) << 16;
      }
    }
  }

  // Labels, on top, at the final resolution.
  for (const draw::Panel& panel : list.panels) {
    PanelWork work;
    fit_depth_range(work, panel);
    const draw::ViewTransform vt = draw::make_view_transform(panel.camera, panel.viewport, work.near, work.far);
    for (const auto& l : panel.labels) {
      const draw::Vec2 a = l.in_pixels ? draw::Vec2(l.anchor.head<2>()) : draw::Vec2(vt.world_to_pixel(l.anchor).head<2>());
      composite_label(img, panel.viewport, l, a, px_per_pt_1x, list.background, result.warnings,
                      settings_.object_ids ? &result.object_ids : nullptr);
    }
  }
  timer.mark("flip and labels");
  return result;
}

}  // namespace geofig::render
