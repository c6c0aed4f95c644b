#include "render/program_uniforms.h"

namespace geofig::render {

MeshUniforms::MeshUniforms(const Program& p)
    : world_to_clip(p, "u_world_to_clip"), eye(p, "u_eye"), key_dir(p, "u_key_dir"), fill_dir(p, "u_fill_dir"),
      id_mode(p, "u_id_mode"), id(p, "u_id"), color(p, "u_color"), shading(p, "u_shading") {}

PeelUniforms::PeelUniforms(const Program& p)
    : peel(p, "u_peel"), first_layer(p, "u_first_layer"), depth_only(p, "u_depth_only"), face(p, "u_face"),
      opaque_depth(p, "u_opaque_depth"), prev_depth(p, "u_prev_depth"), has_opaque(p, "u_has_opaque"),
      decided_depth(p, "u_decided_depth"), has_decided(p, "u_has_decided"), once(p, "u_once"),
      once_depth(p, "u_once_depth"), once_id(p, "u_once_id") {}

DecidedDepthUniforms::DecidedDepthUniforms(const Program& p)
    : world_to_clip(p, "u_world_to_clip"), opaque_depth(p, "u_opaque_depth"), decided_depth(p, "u_decided_depth"),
      shift(p, "u_shift") {}

InkUniforms::InkUniforms(const Program& p)
    : id_mode(p, "u_id_mode"), viewport(p, "u_viewport"), pass(p, "u_pass"), near(p, "u_near"), far(p, "u_far"),
      ortho(p, "u_ortho"), hidden_dash(p, "u_hidden_dash"), hidden_fade(p, "u_hidden_fade"), paper(p, "u_paper"),
      opaque_depth(p, "u_opaque_depth"), prev_depth(p, "u_prev_depth"), layer_depth(p, "u_layer_depth"),
      nearest_depth(p, "u_nearest_depth"), has_opaque(p, "u_has_opaque"), prev_is_opaque(p, "u_prev_is_opaque"),
      has_nearest(p, "u_has_nearest") {}

ResolveUniforms::ResolveUniforms(const Program& p)
    : color(p, "u_color"), depth(p, "u_depth"), origin(p, "u_origin"), samples(p, "u_samples") {}

InkCompositeUniforms::InkCompositeUniforms(const Program& p) : scratch(p, "u_scratch") {}
DownsampleUniforms::DownsampleUniforms(const Program& p) : source(p, "u_source"), factor(p, "u_factor") {}

}  // namespace geofig::render
