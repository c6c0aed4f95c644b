# The determinant as a volume: the parallelepiped spanned by the columns a, b,
# c of A has the signed volume det A = a . (b x c). The box's faces are
# translucent, its edges solid where seen and dashed behind the faces; the
# number in the label is the box's own, computed by the core.
figure: {size: ["10 cm", "8 cm"], dpi: 200, crop: content, margin: 2 mm}
camera: {elevation: 22, azimuth: -58, fit: content, fov: 28}
let:
  a: {vector: [1.6, 0.2, 0]}
  b: {vector: [0.5, 1.3, 0.1]}
  c: {vector: [0.3, 0.4, 1.2]}
draw:
  - box: {span: [a, b, c]}
    color: sky
    opacity: 0.35
    label: '\det[\vec{a}\;\vec{b}\;\vec{c}]'
    value: .3f
  - vector: a
    color: red
    label: '\vec{a}'
  - vector: b
    color: green
    label: '\vec{b}'
  - vector: c
    color: blue
    label: '\vec{c}'
