# Fig. 3.11 (notes § 3.5): one point x in two affine coordinate systems
# (o, beta) and (o', beta'). Its position vectors x from o and x' from o',
# and the vector o' from o to o', satisfy x = o' + x' (eq. 3.17); in
# coordinates x_beta = A x'_beta' + o'_beta (eq. 3.19), computed here by the
# core and printed by `geofig inspect`.
figure: {width: a4-article, dpi: 300}
camera: {projection: orthographic, fit: content}
let:
  F: {frame: {origin: [0, 0], basis: [[1, 0], [0.3, 0.9]]}}
  G: {frame: {origin: [2.6, 0.5], basis: [[0.8, 0.5], [-0.4, 0.8]]}}
  x: {point: [2.6, 2.2]}
  x_in_F: {coordinates: {of: x, in: F}}
  x_in_G: {coordinates: {of: x, in: G}}
  o_prime_in_F: {coordinates: {of: G.origin, in: F}}
draw:
  - frame: F
    color: blue
    labels: ['\vec{b}_1', '\vec{b}_2']
    origin_label: 'o'
  - frame: G
    color: red
    labels: ['\vec{b}''_1', {text: '\vec{b}''_2', placement: left}]
    origin_label: {text: "o'", placement: below_right}
  - vector: G.origin
    color: black
    label_at: middle
    label: {text: "\\vec{o}'", placement: below}
  - arrow: {from: origin, to: x}
    color: blue
    label_at: middle
    label: {text: '\vec{x}', placement: above_left}
  - arrow: {from: G.origin, to: x}
    color: red
    label_at: middle
    label: {text: "\\vec{x}'", placement: right}
  - point: x
    label: {text: 'x', placement: above}
  - parallelogram: {span: [x_in_F.x * F.b1, x_in_F.y * F.b2]}
    color: blue
    width: 0.5
  - parallelogram: {span: [x_in_G.x * G.b1, x_in_G.y * G.b2]}
    at: G.origin
    color: red
    width: 0.5
  - label: '\beta'
    at: [0.55, -0.12]
    color: blue
    placement: below
  - label: "\\beta'"
    at: G.origin + 0.5 * G.b1
    color: red
    placement: below_right
