# Fig. 3.6 (notes § 3.3): bound vectors b1, b2, x at o and their translates
# b1', b2', x' at o', all moved by the same translation t. The coordinates of
# x in [b1, b2] equal those of x' in [b1', b2'] (computed by the core, both
# printed by `geofig inspect`): the two dashed parallelograms are congruent.
figure: {width: a4-article, height: 7.73 cm, dpi: 300}
camera: {projection: orthographic, fit: content}
let:
  t: {vector: [2.0, -0.75]}
  F: {frame: {origin: [0, 0], basis: [[0.75, 0.05], [0.3, 0.65]]}}
  G: {frame: {origin: t, basis: [F.b1, F.b2]}}
  x: {vector: [1.05, 1.35]}
  x_in_F: {coordinates: {of: x, in: F}}
  x_in_G: {coordinates: {of: G.origin + x, in: G}}
draw:
  - parallelogram: {span: [x_in_F.x * F.b1, x_in_F.y * F.b2]}
    color: grey
    width: 0.5
  - parallelogram: {span: [x_in_G.x * G.b1, x_in_G.y * G.b2]}
    at: G.origin
    color: grey
    width: 0.5
  - arrow: {from: F.origin, to: G.origin}
    color: grey
    dashed: true
    width: 0.6
  - arrow: {from: x, to: G.origin + x}
    color: grey
    dashed: true
    width: 0.6
  - frame: F
    color: blue
    labels: ['\vec{b}_1', '\vec{b}_2']
    origin_label: {text: 'o', placement: below_left}
  - frame: G
    color: blue
    labels: ["\\vec{b}'_1", "\\vec{b}'_2"]
    origin_label: {text: "o'", placement: below_left}
  - vector: x
    color: red
    label: {text: '\vec{x}', placement: above}
  - vector: x
    at: G.origin
    color: red
    label: {text: "\\vec{x}'", placement: above}
