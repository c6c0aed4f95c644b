#include "render/gpu_resources.h"

#include "render/ink_builder.h"
#include "render/panel_work.h"
#include "render/shader_sources.h"

namespace geofig::render {

GpuResources::GpuResources(const GlApi& g)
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

}  // namespace geofig::render
