// A cone head decided as a whole against the glass it lies in
// (draw/whole_head.h): over the pixels where the head is the nearest opaque
// surface, the depth the translucent surfaces are held against there becomes
// one depth for the whole head, in front of every surface that cuts it or
// behind them (render/panel_work.cpp), so a surface through the head
// is over all of it or over none of it. Nothing else reads this depth: ink is
// still decided against the surfaces themselves.
// A shaft lying in glass moves its own depth instead, by a world offset
// along the line of sight (u_shift.w = 1).
in vec3 v_world;
uniform mat4 u_world_to_clip;
uniform sampler2D u_opaque_depth;
uniform float u_decided_depth;  // window depth
uniform vec4 u_shift;
out vec4 o_color;

void main() {
  // Another surface in front: the head's own depth, resolved from sample 0
  // of the multisampled pass, lies within its change across a pixel.
  float z = gl_FragCoord.z;
  if (z > texelFetch(u_opaque_depth, ivec2(gl_FragCoord.xy), 0).r + 1.5 * fwidth(z) + 1e-7) discard;
  gl_FragDepth = u_decided_depth;
  if (u_shift.w > 0.5) {
    vec4 c = u_world_to_clip * vec4(v_world + u_shift.xyz, 1.0);
    // Below 1: the decided depth is read as one where it is below 1.
    gl_FragDepth = c.w <= 0.0 ? 0.0 : clamp(0.5 * c.z / c.w + 0.5, 0.0, 0.99999994);
  }
  o_color = vec4(0.0);
}
