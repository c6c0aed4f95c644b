#include "render/gpu_resources.h"

#include <cstddef>
#include <string>

#include "render/ink_builder.h"
#include "render/panel_work.h"
#include "render/shader_sources.h"

namespace geofig::render {

// The vertex layouts as the shaders read them (mesh.vert, ink.vert: locations
// 0, 1, … in this order, floats, tightly packed).
static_assert(offsetof(MeshVertex, position) == 0 && offsetof(MeshVertex, normal) == 3 * sizeof(float) &&
              sizeof(MeshVertex) == 6 * sizeof(float));
static_assert(offsetof(InkVertex, pixel) == 0 && offsetof(InkVertex, geom0) == 3 * sizeof(float) &&
              offsetof(InkVertex, geom1) == 7 * sizeof(float) && offsetof(InkVertex, style) == 11 * sizeof(float) &&
              offsetof(InkVertex, color) == 15 * sizeof(float) && offsetof(InkVertex, dash) == 19 * sizeof(float) &&
              offsetof(InkVertex, whole) == 23 * sizeof(float) && sizeof(InkVertex) == 27 * sizeof(float));

namespace {
const std::string opaque_mesh_common = std::string(shader_sources::common_glsl) + "\n#define MESH_OPAQUE_ONLY\n";
}  // namespace

GpuResources::GpuResources(const GlApi& g)
    : gl(g),
      opaque_mesh(g, "mesh", shader_sources::mesh_vert, shader_sources::mesh_frag, opaque_mesh_common.c_str()),
      mesh(g, "mesh", shader_sources::mesh_vert, shader_sources::mesh_frag, shader_sources::common_glsl),
      ink(g, "ink", shader_sources::ink_vert, shader_sources::ink_frag, shader_sources::common_glsl),
      resolve(g, "resolve", shader_sources::fullscreen_vert, shader_sources::resolve_frag),
      downsample(g, "downsample", shader_sources::fullscreen_vert, shader_sources::downsample_frag),
      decided_depth(g, "decided depth", shader_sources::mesh_vert, shader_sources::decided_depth_frag),
      ink_composite(g, "ink composite", shader_sources::fullscreen_vert, shader_sources::ink_composite_frag),
      opaque_mesh_u(opaque_mesh), mesh_u(mesh), peel_u(mesh), decided_depth_u(decided_depth), ink_u(ink), resolve_u(resolve), downsample_u(downsample), ink_composite_u(ink_composite),
      mesh_vao(make_vertex_array(g)), mesh_vbo(make_buffer(g)), mesh_ibo(make_buffer(g)),
      ink_vao(make_vertex_array(g)), ink_vbo(make_buffer(g)), empty_vao(make_vertex_array(g)),
      query(make_query(g)) {
  gl.BindVertexArray(mesh_vao.id());
  gl.BindBuffer(GL_ARRAY_BUFFER, mesh_vbo.id());
  gl.BindBuffer(GL_ELEMENT_ARRAY_BUFFER, mesh_ibo.id());
  gl.EnableVertexAttribArray(0);
  gl.VertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(MeshVertex), reinterpret_cast<void*>(offsetof(MeshVertex, position)));
  gl.EnableVertexAttribArray(1);
  gl.VertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, sizeof(MeshVertex), reinterpret_cast<void*>(offsetof(MeshVertex, normal)));
  gl.BindVertexArray(ink_vao.id());
  gl.BindBuffer(GL_ARRAY_BUFFER, ink_vbo.id());
  struct Attribute {
    GLint floats;
    size_t offset;
  };
  const Attribute ink_layout[] = {{3, offsetof(InkVertex, pixel)}, {4, offsetof(InkVertex, geom0)}, {4, offsetof(InkVertex, geom1)},
                           {4, offsetof(InkVertex, style)}, {4, offsetof(InkVertex, color)}, {4, offsetof(InkVertex, dash)},
                           {4, offsetof(InkVertex, whole)}};
  for (GLuint i = 0; i < 7; ++i) {
    gl.EnableVertexAttribArray(i);
    gl.VertexAttribPointer(i, ink_layout[i].floats, GL_FLOAT, GL_FALSE, sizeof(InkVertex),
                          reinterpret_cast<void*>(ink_layout[i].offset));
  }
  gl.BindVertexArray(0);
}

}  // namespace geofig::render
