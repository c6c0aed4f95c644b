// An item's ink composited once (render/ink_stages.h): the scratch target
// holds its coverage taken at its largest where its quads overlap, as
// premultiplied colour; laid down here with the blending of the pass that
// drew it. Where the scratch holds no ink (cleared to 0) nothing changes.
uniform sampler2D u_scratch;
out vec4 o_color;

void main() { o_color = texelFetch(u_scratch, ivec2(gl_FragCoord.xy), 0); }
