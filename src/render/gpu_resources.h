// Every GL object a Renderer keeps: the programs, the vertex arrays and
// buffers the panels are uploaded into, the occlusion query of depth peeling,
// and the targets. Made once per context, destroyed before it.
#pragma once

#include "render/gl_object.h"
#include "render/program.h"
#include "render/program_uniforms.h"
#include "render/render_targets.h"

namespace geofig::render {

struct GpuResources {
  const GlApi& gl;
  Program opaque_mesh, mesh, ink, resolve, downsample;  // mesh.frag twice: the opaque pass's, the peeling passes'
  Program decided_depth;  // mesh.vert with decided_depth.frag
  Program ink_composite;  // an item's ink, gathered in the scratch target, laid down once
  MeshUniforms opaque_mesh_u, mesh_u;  // each program's uniforms, resolved as it is made
  PeelUniforms peel_u;
  DecidedDepthUniforms decided_depth_u;
  InkUniforms ink_u;
  ResolveUniforms resolve_u;
  DownsampleUniforms downsample_u;
  InkCompositeUniforms ink_composite_u;
  GlObject mesh_vao, mesh_vbo, mesh_ibo, ink_vao, ink_vbo, empty_vao, query;
  RenderTargets targets;

  explicit GpuResources(const GlApi& g);
};

}  // namespace geofig::render
