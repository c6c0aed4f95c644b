# Coordinates of a point in a basis, printed by the core: x = x1 b1 + x2 b2
# (eq. 3.11), the numbers in the labels computed, never typed.
figure: {size: ["9 cm", "7 cm"], dpi: 200}
camera: {projection: orthographic, fit: content}
let:
  F: {frame: {origin: [0, 0], basis: [[1, 0.2], [0.4, 0.9]]}}
  x: {point: [2.1, 1.7]}
  c: {coordinates: {of: x, in: F}}
draw:
  - parallelogram: {span: ['c.x * F.b1', 'c.y * F.b2']}
    color: grey
  - frame: F
    color: blue
    labels: ['\vec{b}_1', '\vec{b}_2']
  - vector: x
    color: red
    label: {text: '\vec{x} = {= c.x : .2f}\,\vec{b}_1 + {= c.y : .2f}\,\vec{b}_2', placement: above_left}
