// Ink (strokes, points, flat arrowheads) arrives already projected: pixel
// coordinates of the supersampled target, y down, and NDC depth.
layout(location = 0) in vec3 a_pixel;   // x, y in target pixels, z NDC depth
layout(location = 1) in vec4 a_geom0;   // stroke: p0.xy, p1.xy | point: center.xy, radius, ring | tri: a.xy, b.xy
layout(location = 2) in vec4 a_geom1;   // stroke: arc0, z0, z1, - | point: z | tri: c.xy, z
layout(location = 3) in vec4 a_style;   // kind, half width (px), hidden style, object id
layout(location = 4) in vec4 a_color;
layout(location = 5) in vec4 a_dash;    // on, off, on, off (px); 0 = solid
layout(location = 6) in vec4 a_whole;   // a stroke drawn as a whole: its path's other point, where (render/ink_vertex.h)
uniform vec4 u_viewport;  // the panel in target pixels: x, y (top-down), width, height
out vec2 v_pixel;
flat out vec4 v_geom0;
flat out vec4 v_geom1;
flat out vec4 v_style;
flat out vec4 v_color;
flat out vec4 v_dash;
flat out vec4 v_whole;
void main() {
  v_pixel = a_pixel.xy;
  v_geom0 = a_geom0;
  v_geom1 = a_geom1;
  v_style = a_style;
  v_color = a_color;
  v_dash = a_dash;
  v_whole = a_whole;
  vec2 ndc = vec2(2.0 * (a_pixel.x - u_viewport.x) / u_viewport.z - 1.0,
                  1.0 - 2.0 * (a_pixel.y - u_viewport.y) / u_viewport.w);
  gl_Position = vec4(ndc, a_pixel.z, 1.0);
}
