# Fig. 3.5 (notes § 3.2): coordinates are the unique scalars x1, x2 that
# combine the independent basic vectors b1, b2 into x, x = x1 b1 + x2 b2
# (eq. 3.11). The core solves for x1, x2 (`geofig inspect` prints them);
# the dashed parallelogram with sides x1 b1 and x2 b2 has x as its diagonal.
figure: {width: a4-article, dpi: 300}
camera: {projection: orthographic, fit: content}
let:
  F: {frame: {origin: [0, 0], basis: [[1, 0.15], [0.35, 0.8]]}}
  x: {point: [2.3, 1.9]}
  c: {coordinates: {of: x, in: F}}
  x1_b1: {vector: c.x * F.b1}
  x2_b2: {vector: c.y * F.b2}
draw:
  - parallelogram: {span: [x1_b1, x2_b2]}
    color: grey
    width: 0.6
  - vector: x1_b1
    color: grey
    width: 0.9
    label: {text: 'x_1\vec{b}_1', placement: below}
  - vector: x2_b2
    color: grey
    width: 0.9
    label: {text: 'x_2\vec{b}_2', placement: above_left}
  - frame: F
    color: blue
    labels: ['\vec{b}_1', '\vec{b}_2']
    origin_label: 'o'
  - vector: x
    color: red
    label: {text: '\vec{x}', placement: above_right}
