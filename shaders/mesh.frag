// Opaque and translucent surfaces. Shading is computed here, in sRGB-encoded
// colour as the style gives it: two soft lights from near the camera, no
// shadows. Output is premultiplied. Compiled twice: with MESH_OPAQUE_ONLY for
// the opaque pass, which then has no discard (llvmpipe tests depth before
// shading, and its multisampled opaque pass ran about a third faster when
// measured), and without it for the peeling passes.
in vec3 v_world;
in vec3 v_normal;
uniform vec4 u_color;         // sRGB, straight alpha
uniform int u_shading;        // 0 unlit, 1 flat, 2 lit
uniform vec3 u_eye;
uniform vec3 u_key_dir;       // towards the key light, world
uniform vec3 u_fill_dir;      // towards the fill light, world
#ifndef MESH_OPAQUE_ONLY
uniform int u_peel;           // 0: opaque pass; 1: peel depth pass or colour pass
uniform sampler2D u_opaque_depth;
uniform int u_has_opaque;     // 0: the panel has no opaque surface, its depth is the far plane everywhere
uniform sampler2D u_prev_depth;
uniform int u_first_layer;
uniform int u_depth_only;     // a peel depth pass: the colour is masked, skip shading
uniform int u_face;           // 0: every fragment; 1: only those facing away; 2: only those facing the eye
uniform sampler2D u_decided_depth;  // below 1: a cone head's depth decided whole (decided_depth.frag), held instead of the opaque
uniform int u_has_decided;
uniform int u_once;                 // 1: composited once, at its nearest surface (a faint cone arrow)
uniform sampler2D u_once_depth;     // the nearest surface of the draws composited once
uniform sampler2D u_once_id;        // whose it is: its object id
#endif
uniform int u_id_mode;        // 1: write u_id instead of the colour
uniform vec4 u_id;
out vec4 o_color;

void main() {
#ifndef MESH_OPAQUE_ONLY
  if (u_face != FACES_ALL) {
    // Facing by the outward normal (the tessellators' normals point out of the body).
    bool toward = u_shading == SHADING_FLAT ? gl_FrontFacing : dot(v_normal, u_eye - v_world) > 0.0;
    if ((u_face == FACES_EYE) != toward) discard;
  }
  if (u_peel == MESH_PASS_PEEL) {
    ivec2 px = ivec2(gl_FragCoord.xy);
    float z = gl_FragCoord.z;
    float occluder = texelFetch(u_opaque_depth, px, 0).r;
    if (u_has_decided == 1) {
      float decided = texelFetch(u_decided_depth, px, 0).r;
      if (decided < 1.0) occluder = decided;
    }
    if (u_has_opaque == 1 && z >= occluder) discard;
    if (u_first_layer == 0 && z >= texelFetch(u_prev_depth, px, 0).r) discard;
    // A faint cone arrow is one object at its opacity: its far side and the
    // shaft inside its head are not laid over its near side where that near
    // side is the nearest of the panel's faint cone arrows (render/panel_work.h).
    if (u_once == 1 && z > texelFetch(u_once_depth, px, 0).r &&
        all(lessThan(abs(texelFetch(u_once_id, px, 0) - u_id), vec4(0.5 / 255.0))))
      discard;
    if (u_depth_only == 1) {
      o_color = vec4(0.0);
      return;
    }
  }
#endif
  if (u_id_mode == ID_MODE_OBJECT_ID) {
    o_color = u_id;
    return;
  }
  vec3 rgb = u_color.rgb;
  if (u_shading != SHADING_UNLIT) {
    vec3 n = u_shading == SHADING_FLAT ? normalize(cross(dFdx(v_world), dFdy(v_world))) : normalize(v_normal);
    vec3 view = normalize(u_eye - v_world);
    if (dot(n, view) < 0.0) n = -n;  // two-sided: the inside of a sphere is lit too
    float key = max(dot(n, u_key_dir), 0.0);
    float fill = max(dot(n, u_fill_dir), 0.0);
    vec3 h = normalize(u_key_dir + view);
    float spec = pow(max(dot(n, h), 0.0), 48.0);
    rgb = rgb * (0.42 + 0.50 * key + 0.18 * fill) + vec3(0.16 * spec);
  }
  rgb = clamp(rgb, 0.0, 1.0);
  o_color = vec4(rgb * u_color.a, u_color.a);
}
