# Dimension lines in 3D: the edges of a block measured beside it, each line
# moved off the body by its offset, with extension lines, ticks or arrows,
# and the distance the core computes; the diagonal dimensioned along itself.
figure: {size: ["11 cm", "8 cm"], dpi: 200, crop: content, margin: 2.5 mm}
camera: {elevation: 25, azimuth: -55, fit: content, fov: 28}
let:
  o: {point: [0, 0, 0]}
  a: {vector: [2.4, 0, 0]}
  b: {vector: [0, 1.5, 0]}
  c: {vector: [0, 0, 0.8]}
draw:
  - box: {span: [a, b, c]}
    color: sand
    opacity: 1
  - dimension: {from: o, to: a, offset: [0, -0.45, 0]}
    label: l
    value: .2f
  - dimension: {from: a, to: 'a + b', offset: [0.45, 0, 0]}
    value: .2f
  - dimension: {from: 'a + b', to: 'a + b + c', offset: [0.4, 0.4, 0], ends: arrows}
    value: .2f
  - segment: [o, 'a + b + c']
    dashed: true
    width: 0.6
  - dimension: {from: 'b + c', to: 'a + b + c', offset: [0, 0, 0.35]}
    color: blue
    label: w
