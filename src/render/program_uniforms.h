// The uniforms of the renderer's programs (shaders/mesh.*, ink.*,
// resolve.frag, downsample.frag), one typed handle each, resolved when the programs are made
// (GpuResources): the names are written here once, beside the shaders'
// declarations, and a missing one stops the renderer at start-up.
#pragma once

#include <Eigen/Core>

#include "render/program.h"
#include "render/shader_contract.h"

namespace geofig::render {

// shaders/mesh.*: what both of its programs have (the opaque pass's and the peeling passes').
struct MeshUniforms {
  explicit MeshUniforms(const Program& p);
  Uniform<Eigen::Matrix4f> world_to_clip;
  Uniform<Eigen::Vector3f> eye, key_dir, fill_dir;
  Uniform<IdMode> id_mode;
  Uniform<Eigen::Vector4f> id, color;
  Uniform<draw::Shading> shading;
};

// What only the peeling passes' mesh program has.
struct PeelUniforms {
  explicit PeelUniforms(const Program& p);
  Uniform<MeshPass> peel;
  Uniform<int> first_layer, depth_only;
  Uniform<Faces> face;
  Uniform<int> opaque_depth, prev_depth;  // texture units
  Uniform<int> has_opaque;
  Uniform<int> decided_depth;  // a texture unit: the depth cone heads decided whole put in the opaque one's place
  Uniform<int> has_decided;
  Uniform<int> once;        // 1: the draw is composited once, at its nearest surface (MeshDraw::once)
  Uniform<int> once_depth;  // a texture unit: the nearest surface of the draws composited once
  Uniform<int> once_id;     // a texture unit: whose surface that is (its object id)
};

// shaders/decided_depth.frag (with mesh.vert): a cone head's depth decided whole.
struct DecidedDepthUniforms {
  explicit DecidedDepthUniforms(const Program& p);
  Uniform<Eigen::Matrix4f> world_to_clip;
  Uniform<int> opaque_depth;  // a texture unit
  Uniform<float> decided_depth;
  Uniform<Eigen::Vector4f> shift;  // xyz: a world offset moving the fragment's own depth; w: 1 to use it
};

struct InkUniforms {
  explicit InkUniforms(const Program& p);
  Uniform<IdMode> id_mode;
  Uniform<Eigen::Vector4f> viewport;
  Uniform<InkPass> pass;
  Uniform<float> near, far;
  Uniform<int> ortho;
  Uniform<Eigen::Vector4f> hidden_dash;
  Uniform<float> hidden_fade;
  Uniform<Eigen::Vector3f> paper;
  Uniform<int> opaque_depth, prev_depth, layer_depth, nearest_depth;  // texture units
  Uniform<int> has_opaque, prev_is_opaque, has_nearest;
};

// shaders/resolve.frag
struct ResolveUniforms {
  explicit ResolveUniforms(const Program& p);
  Uniform<int> color, depth;  // texture units
  Uniform<Eigen::Vector2f> origin;
  Uniform<int> samples;
};

// shaders/ink_composite.frag
struct InkCompositeUniforms {
  explicit InkCompositeUniforms(const Program& p);
  Uniform<int> scratch;  // a texture unit
};

struct DownsampleUniforms {
  explicit DownsampleUniforms(const Program& p);
  Uniform<int> source;  // a texture unit
  Uniform<int> factor;
};

}  // namespace geofig::render
