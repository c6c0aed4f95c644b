// Box filter of factor x factor supersamples, averaged in linear light so
// anti-aliased edges keep their weight, then encoded back to sRGB. Reads the
// supersampled target in GL orientation; the caller flips rows for PNG.
uniform sampler2D u_source;
uniform int u_factor;
out vec4 o_color;

vec3 to_linear(vec3 c) { return mix(c / 12.92, pow((c + 0.055) / 1.055, vec3(2.4)), step(0.04045, c)); }
vec3 to_srgb(vec3 c) { return mix(c * 12.92, 1.055 * pow(c, vec3(1.0 / 2.4)) - 0.055, step(0.0031308, c)); }

void main() {
  ivec2 base = ivec2(gl_FragCoord.xy) * u_factor;
  vec3 sum = vec3(0.0);
  for (int j = 0; j < u_factor; ++j)
    for (int i = 0; i < u_factor; ++i) sum += to_linear(texelFetch(u_source, base + ivec2(i, j), 0).rgb);
  o_color = vec4(to_srgb(sum / float(u_factor * u_factor)), 1.0);
}
