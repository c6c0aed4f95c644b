// Analytic anti-aliasing: coverage from the distance to the stroke's centre
// segment (a capsule: round caps and joins for free), to a disc, or to a
// triangle's edges. Dashes by screen arc length. Depth is moved towards the
// camera by a small relative amount, so ink on a surface is not hidden by it.
// Ink does not depth-test against ink: it is composited in painter's order
// (sorted far to near), each fragment into the interval between the
// translucent layers it lies between.
in vec2 v_pixel;
flat in vec4 v_geom0;
flat in vec4 v_geom1;
flat in vec4 v_style;
flat in vec4 v_color;
flat in vec4 v_dash;
flat in vec4 v_whole;  // w > 0: a stroke drawn as a whole (render/ink_vertex.h)
uniform int u_pass;            // 0: hidden parts; 1: between two translucent layers; 2: in front of all
uniform sampler2D u_opaque_depth;
uniform int u_has_opaque;         // 0: no opaque surface in the panel, nothing can hide ink (saves 9 fetches)
uniform sampler2D u_prev_depth;   // the layer behind the interval (the opaque depth at first)
uniform int u_prev_is_opaque;     // then the occluder test alone decides
uniform sampler2D u_layer_depth;  // pass 1: the layer in front of the interval
uniform sampler2D u_nearest_depth;  // the nearest translucent surface (1 where none), when u_has_nearest
uniform int u_has_nearest;
uniform vec4 u_hidden_dash;    // the dash of hidden strokes, px
uniform float u_hidden_fade;   // opacity factor of faded hidden parts
uniform vec3 u_paper;          // the inside of hollow points
uniform int u_id_mode;         // 1: write the object id where the ink covers more than half a pixel
out vec4 o_color;

vec4 id_color(float id) {
  uint i = uint(id + 0.5);
  return vec4(float(i & 255u), float((i >> 8) & 255u), float((i >> 16) & 255u), 255.0) / 255.0;
}

// KIND_*, HIDDEN_*, INK_PASS_* and ID_MODE_* come from render/shader_contract.h.

// Coverage along a dash pattern at arc length s: 1 inside an "on" interval,
// ramping over one pixel at its ends.
float dash_coverage(float s, vec4 dash) {
  float period = dash.x + dash.y + dash.z + dash.w;
  if (dash.x <= 0.0 || period <= 0.0) return 1.0;
  float m = mod(s, period);
  float c1 = clamp(min(m, dash.x - m) + 0.5, 0.0, 1.0);
  float c2 = 0.0;
  if (dash.z > 0.0) {
    float m2 = m - dash.x - dash.y;
    c2 = clamp(min(m2, dash.z - m2) + 0.5, 0.0, 1.0);
  }
  // the wrap-around of the first dash, so a dash is not cut at the period
  float c0 = clamp(min(m - period, dash.x - (m - period)) + 0.5, 0.0, 1.0);
  return max(max(c1, c2), c0);
}

// The opaque depth that decides whether ink is hidden: the farthest within
// one pixel, so a silhouette drawn on its own surface, where the depth falls
// away steeply, is not taken for hidden.
float occluder_depth(ivec2 px) {
  float d = 0.0;
  ivec2 size = textureSize(u_opaque_depth, 0) - 1;
  for (int j = -1; j <= 1; ++j)
    for (int i = -1; i <= 1; ++i) d = max(d, texelFetch(u_opaque_depth, clamp(px + ivec2(i, j), ivec2(0), size), 0).r);
  return d;
}

// A translucent layer's depth as ink is held against it: its farthest
// within one pixel, as the occluder's, so ink lying on a surface seen at a
// slant, whose depth changes by more than the bias across a pixel, is in
// front of it wherever it is decided, not in front at one pixel and behind at
// the next (a vector in a glass plane striped along its length).
float layer_depth_at(sampler2D layer, ivec2 px) {
  float d = 0.0;
  ivec2 size = textureSize(layer, 0) - 1;
  for (int j = -1; j <= 1; ++j)
    for (int i = -1; i <= 1; ++i) d = max(d, texelFetch(layer, clamp(px + ivec2(i, j), ivec2(0), size), 0).r);
  return d;
}
// z < layer_depth_at(layer, px) and z > layer_depth_at(layer, px), the pixel
// itself read first: the farthest within one pixel is never nearer than it,
// so most fragments are decided by one fetch instead of nine.
bool nearer_than_layer(float z, sampler2D layer, ivec2 px) {
  return z < texelFetch(layer, px, 0).r || z < layer_depth_at(layer, px);
}
bool farther_than_layer(float z, sampler2D layer, ivec2 px) {
  return z > texelFetch(layer, px, 0).r && z > layer_depth_at(layer, px);
}

// Ink's window depth for the hidden test: its eye depth moved towards the
// camera by the relative bias draw::look::kInkDepthBias (1e-3), a stroke's
// segment also by its chord's sagitta (draw/chord_sag.h).
float biased_depth(float z_ndc, float lies_within) {
  return window_depth(eye_depth(0.5 * z_ndc + 0.5) * (1.0 - 1e-3) - lies_within);
}

// Whether the point at target pixel `q` and NDC depth `z_ndc` of a stroke is
// drawn in its hidden style, as the passes decide it: behind the opaque
// surfaces, or, for a stroke hidden behind glass too, behind the nearest
// translucent surface (known after the hidden pass). `p`: the fragment's
// own target pixel, from which `q`'s window pixel is found.
bool hidden_styled_at(vec2 q, float z_ndc, float lies_within, bool behind_translucent_too, vec2 p) {
  ivec2 size = textureSize(u_opaque_depth, 0) - 1;
  ivec2 px = clamp(ivec2(floor(gl_FragCoord.xy + vec2(1.0, -1.0) * (q - p))), ivec2(0), size);
  float z = biased_depth(z_ndc, lies_within);
  if (u_has_opaque == 1 && z >= occluder_depth(px)) return true;
  return behind_translucent_too && u_has_nearest == 1 && texelFetch(u_nearest_depth, px, 0).r < 1.0 &&
         !nearer_than_layer(z, u_nearest_depth, px);
}

// Whether sample `i` of an interval (starting at arc length `s0`, samples
// `step_len` apart, at their middles) is drawn in the style of this fragment;
// a point before the path's start counts as alike (a path's own end is no switch).
bool sample_alike(int i, float s0, float step_len, float seg_arc0, float seg_len, vec2 a, vec2 b, bool hidden_self, float lies_within, bool behind_translucent_too, vec2 p) {
  float s = s0 + (float(i) + 0.5) * step_len;
  float t = (s - seg_arc0) / seg_len;
  return s < 0.0 || hidden_styled_at(mix(a, b, t), mix(v_geom1.y, v_geom1.z, t), lies_within, behind_translucent_too, p) == hidden_self;
}

// Whether the interval [s0, s0 + len] of a dash pattern (arc length along
// the path; `on`: a dash, else a gap) is inked where this stroke is drawn
// in it — hidden (`hidden_self`) in the hidden dash, or seen in its own —
// a switch between seen and hidden taken into account (draw/dash_switch.h,
// docs/decisions.md "Clean dash switches"): the pattern's phase runs on along
// the path, and a dash or gap that a switch cuts is decided as a whole by how
// much of it is hidden — a dash less than half hidden is left out, a gap less
// than half hidden inked — so no sliver of either is left at the switch.
// Sampled along the segment's line every half pixel, its two ends first (most
// intervals are hidden whole); points before the path's start count as
// hidden (a path's own end is no switch).
bool interval_inked(float s0, float len, bool on, bool hidden_self, float seg_arc0, float lies_within, bool behind_translucent_too, vec2 p) {
  vec2 a = v_geom0.xy, b = v_geom0.zw;
  float seg_len = max(length(b - a), 1e-6);
  int n = clamp(int(ceil(len / 0.5)), 2, 64);
  float step_len = len / float(n);
  int alike = 0;  // samples drawn in the same style as this fragment
  // The two ends first, on their own: most intervals are alike at both, and
  // a loop over every sample that skips all but two still costs llvmpipe
  // each of its iterations for every fragment.
  for (int e = 0; e < 2; ++e)
    if (sample_alike(e == 0 ? 0 : n - 1, s0, step_len, seg_arc0, seg_len, a, b, hidden_self, lies_within, behind_translucent_too, p)) ++alike;
  if (alike == 2) return on;  // alike at both ends: no switch cuts it
  // drawn otherwise at both ends: a run inside it (a line passing behind a
  // thin edge) is gap, never ink that would read as the line passing in front
  if (alike == 0) return false;
  for (int i = 1; i < n - 1; ++i)
    if (sample_alike(i, s0, step_len, seg_arc0, seg_len, a, b, hidden_self, lies_within, behind_translucent_too, p)) ++alike;
  if (alike == n) return on;
  bool mostly_alike = 2 * alike >= n;
  return on == mostly_alike;
}

// A dash pattern's coverage at arc length `along`, switches taken into
// account: the inked part of the pixel-wide window about it, over the
// interval it lies in and the ones next to it (a left-out dash leaves no
// anti-aliased rim in the gap beside it).
float switch_dash_coverage(float along, vec4 dash, bool hidden_self, float seg_arc0, float lies_within, bool behind_translucent_too, vec2 p) {
  float period = dash.x + dash.y + dash.z + dash.w;
  if (dash.x <= 0.0 || period <= 0.0) return 1.0;
  float lengths[4] = float[4](dash.x, dash.y, dash.z, dash.w);
  int count = dash.z > 0.0 ? 4 : 2;
  float m = mod(along, period);
  int k = 0;
  float lo = 0.0;
  while (k < count - 1 && m >= lo + lengths[k]) { lo += lengths[k]; ++k; }
  float coverage = 0.0;
  // this interval, then the one before and the one after
  for (int j = 0; j < 3; ++j) {
    int offset = j == 0 ? 0 : (j == 1 ? -1 : 1);
    int kk = k;
    float start = along - m + lo;
    if (offset == -1) { kk = (k + count - 1) % count; start -= lengths[kk]; }
    if (offset == 1) { start += lengths[k]; kk = (k + 1) % count; }
    float len = lengths[kk];
    float overlap = clamp(min(start + len, along + 0.5) - max(start, along - 0.5), 0.0, 1.0);
    if (overlap <= 0.0 || len <= 0.0) continue;
    if (interval_inked(start, len, kk % 2 == 0, hidden_self, seg_arc0, lies_within, behind_translucent_too, p)) coverage += overlap;
  }
  return clamp(coverage, 0.0, 1.0);
}

// The path of a stroke drawn as a whole (draw/whole_mark.h), in target
// pixels and NDC depth: this segment and the point v_whole carries before or
// after it. Returns how many points it has (2 or 3).
int whole_path(out vec3 q[3]) {
  vec3 a = vec3(v_geom0.xy, v_geom1.y), b = vec3(v_geom0.zw, v_geom1.z), c = v_whole.xyz;
  int where = int(v_whole.w + 0.5);
  q[0] = where == 2 ? c : a;
  q[1] = where == 2 ? a : b;
  q[2] = where == 1 ? c : b;
  return where == 3 ? 2 : 3;
}

// Whether a mark drawn as a whole is in its hidden style: WHOLE_MARK_HIDDEN_FROM
// or more of its samples (the middles of WHOLE_MARK_SAMPLES equal lengths of its path,
// draw::WholeMarkPath::samples) behind an opaque surface — or, with
// `behind_translucent_too`, behind the nearest translucent one too — each
// asked as a stroke's centre line is.
bool whole_mark_hidden(vec3 q[3], int n, vec2 p, bool behind_translucent_too) {
  float l0 = length(q[1].xy - q[0].xy), l1 = n == 3 ? length(q[2].xy - q[1].xy) : 0.0;
  float total = l0 + l1;
  int hidden_samples = 0;
  for (int k = 0; k < WHOLE_MARK_SAMPLES; ++k) {
    float s = (float(k) + 0.5) * total / float(WHOLE_MARK_SAMPLES);
    vec3 x = (n == 2 || s <= l0) ? mix(q[0], q[1], l0 > 0.0 ? s / l0 : 0.0) : mix(q[1], q[2], l1 > 0.0 ? (s - l0) / l1 : 0.0);
    if (hidden_styled_at(x.xy, x.z, 0.0, behind_translucent_too, p)) ++hidden_samples;
  }
  return hidden_samples >= WHOLE_MARK_HIDDEN_FROM;
}

float edge(vec2 a, vec2 b, vec2 p) {  // signed distance, positive inside (counter-clockwise in y-down)
  vec2 d = normalize(b - a);
  return (p - a).x * d.y - (p - a).y * d.x;
}

void main() {
  int kind = int(v_style.x + 0.5);
  int hidden_code = int(v_style.z + 0.5);
  bool behind_translucent_too = hidden_code >= HIDDEN_BEHIND_TRANSLUCENT;
  int hidden = behind_translucent_too ? hidden_code - HIDDEN_BEHIND_TRANSLUCENT : hidden_code;
  vec2 p = v_pixel;
  float coverage;
  float z_ndc;
  float along = 0.0;   // arc length for dashes (strokes only)
  // Where the surfaces are asked whether this ink is hidden (target pixels),
  // and at what depth: never fragment by fragment, so ink lying on a tilted
  // surface is not cut by it (draw/look.h, "ink on a surface"). A point as a
  // whole at its centre; a stroke across its width at its centre line; a
  // head as a whole at its centroid.
  vec2 decided_at = p;
  if (kind == KIND_STROKE) {
    vec2 a = v_geom0.xy, b = v_geom0.zw;
    vec2 ab = b - a;
    float len2 = max(dot(ab, ab), 1e-12);
    float t = clamp(dot(p - a, ab) / len2, 0.0, 1.0);
    float d = length(p - (a + t * ab));
    coverage = clamp(v_style.y + 0.5 - d, 0.0, 1.0);
    along = v_geom1.x + t * sqrt(len2);
    z_ndc = mix(v_geom1.y, v_geom1.z, t);
    decided_at = a + t * ab;
  } else if (kind == KIND_POINT) {
    float d = length(p - v_geom0.xy);
    coverage = clamp(v_geom0.z + 0.5 - d, 0.0, 1.0);
    z_ndc = v_geom1.x;
    decided_at = v_geom0.xy;
  } else {
    vec2 a = v_geom0.xy, b = v_geom0.zw, c = v_geom1.xy;
    float s = sign(edge(a, b, c));
    float d = min(min(s * edge(a, b, p), s * edge(b, c, p)), s * edge(c, a, p));
    coverage = clamp(d + 0.5, 0.0, 1.0);
    z_ndc = v_geom1.z;  // the depth at the centroid
    decided_at = (a + b + c) / 3.0;
  }
  if (coverage <= 0.0) discard;

  // A relative eye-depth bias of 1e-3 towards the camera (draw::look::kInkDepthBias),
  // and a stroke's segment also its chord's sagitta (geom1.w, draw/chord_sag.h).
  float lies_within = kind == KIND_STROKE ? v_geom1.w : 0.0;
  float z = biased_depth(z_ndc, lies_within);

  // Target pixels are y down and window pixels y up: the same offset from this
  // fragment, mirrored in y.
  ivec2 size = textureSize(u_opaque_depth, 0) - 1;
  ivec2 px = clamp(ivec2(floor(gl_FragCoord.xy + vec2(1.0, -1.0) * (decided_at - p))), ivec2(0), size);
  // A mark drawn as a whole (a right-angle square, draw/whole_mark.h): its
  // style decided by how much of it is hidden (behind the opaque surfaces,
  // and with `hidden_behind: all` behind glass too, known after the hidden
  // pass); seen, its parts behind a surface are still covered by it, and
  // glass over a part of it still tints that part (the tests below, at each
  // fragment).
  bool whole = kind == KIND_STROKE && v_whole.w > 0.5 && hidden != HIDDEN_ON_TOP;
  bool whole_hidden = false, whole_glass_hidden = false;
  if (whole) {
    vec3 q[3];
    int n = whole_path(q);
    whole_hidden = u_has_opaque == 1 && whole_mark_hidden(q, n, p, false);
    whole_glass_hidden = !whole_hidden && behind_translucent_too && u_pass != INK_PASS_HIDDEN && u_has_nearest == 1 &&
                         whole_mark_hidden(q, n, p, true);
  }
  vec4 color = v_color;
  // A stroke's own dash; where it is drawn in the dashed hidden style the
  // hidden dash replaces it (draw/look.h), the phase running on along the path.
  vec4 dash = v_dash;
  bool hidden_dashed = false;
  if (u_pass == INK_PASS_HIDDEN) {
    // Only the parts behind an opaque surface, in their hidden style (a
    // whole mark all of it, or none).
    if (hidden == HIDDEN_HIDE || hidden == HIDDEN_ON_TOP || (whole ? !whole_hidden : z < occluder_depth(px))) discard;
    if (hidden == HIDDEN_DASHED && kind == KIND_STROKE) hidden_dashed = true;
    else color.a *= u_hidden_fade;
  } else if (hidden == HIDDEN_ON_TOP) {
    if (u_pass == INK_PASS_BETWEEN_LAYERS) discard;  // drawn once, over everything, in the last pass
  } else {
    if (whole_hidden || (u_has_opaque == 1 && z >= occluder_depth(px))) discard;
    // Ink in front of every translucent surface where it is decided goes
    // after every layer (the front pass), not into the first pass whose layer
    // has no surface there: its other pixels may lie inside a layer's
    // silhouette, which would then be composited over them.
    bool in_front_of_all = u_has_nearest == 1 && nearer_than_layer(z, u_nearest_depth, px);
    if (u_pass == INK_PASS_BETWEEN_LAYERS && in_front_of_all) discard;
    if (u_prev_is_opaque == 0 && !(u_pass == INK_PASS_FRONT && in_front_of_all) && !nearer_than_layer(z, u_prev_depth, px))
      discard;
    if (u_pass == INK_PASS_BETWEEN_LAYERS && !farther_than_layer(z, u_layer_depth, px)) discard;
    // Behind a translucent layer, in the hidden style when the stroke asks for
    // it. Where a layer has no surface its depth is the cleared 0: the ink
    // there is in front of every surface of the pixel, drawn as it is.
    // A mark drawn as a whole: in that style all along, or nowhere.
    bool glass_styled = whole ? whole_glass_hidden : u_pass == INK_PASS_BETWEEN_LAYERS && texelFetch(u_layer_depth, px, 0).r > 0.0;
    if (behind_translucent_too && glass_styled) {
      if (hidden == HIDDEN_HIDE) discard;
      if (hidden == HIDDEN_DASHED && kind == KIND_STROKE) hidden_dashed = true;
      else color.a *= u_hidden_fade;
    }
  }
  // A stroke's own dash cut where it goes behind a surface (it is then
  // drawn in the hidden dash or not at all) is cleaned up at the switch as
  // the hidden dash is; a faded hidden part goes on in the same pattern.
  if (whole)  // one style all along: no switch to clean up
    coverage *= dash_coverage(along, hidden_dashed ? u_hidden_dash : dash);
  else if (hidden_dashed)
    coverage *= switch_dash_coverage(along, u_hidden_dash, true, v_geom1.x, lies_within, behind_translucent_too, p);
  else if (kind == KIND_STROKE && dash.x > 0.0 && (hidden == HIDDEN_DASHED || hidden == HIDDEN_HIDE))
    coverage *= switch_dash_coverage(along, dash, false, v_geom1.x, lies_within, behind_translucent_too, p);
  else if (kind == KIND_STROKE)
    coverage *= dash_coverage(along, dash);
  vec3 rgb = color.rgb;
  if (kind == KIND_POINT && v_geom0.w > 0.0) {
    // hollow: paper inside the ring
    float d = length(p - v_geom0.xy);
    float inner = clamp(v_geom0.z - v_geom0.w - d + 0.5, 0.0, 1.0);
    rgb = mix(rgb, u_paper, inner);
  }
  float alpha = color.a * coverage;
  if (alpha <= 0.0) discard;
  if (u_id_mode == ID_MODE_OBJECT_ID) {
    if (coverage < 0.5) discard;
    o_color = id_color(v_style.w);
    return;
  }
  o_color = vec4(rgb * alpha, alpha);
}
