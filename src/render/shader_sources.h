// The GLSL sources of shaders/, embedded at build time (cmake/embed_shaders.cmake).
#pragma once

namespace geofig::render::shader_sources {
extern const char* const common_glsl;
extern const char* const mesh_vert;
extern const char* const mesh_frag;
extern const char* const decided_depth_frag;
extern const char* const ink_vert;
extern const char* const ink_frag;
extern const char* const fullscreen_vert;
extern const char* const resolve_frag;
extern const char* const downsample_frag;
extern const char* const ink_composite_frag;
}  // namespace geofig::render::shader_sources
