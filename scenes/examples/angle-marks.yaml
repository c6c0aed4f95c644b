# Angles marked where they are, with the core's value: between two vectors
# in their plane, between a line and a plane (against the line's projection),
# and a right angle, which the mark draws as a square.
figure: {size: ["11 cm", "8 cm"], dpi: 200, crop: content, margin: 2 mm}
camera: {elevation: 24, azimuth: -62, fit: content, fov: 28}
let:
  u: {vector: [1.8, 0, 0]}
  v: {vector: [1.2, 1.1, 0.9]}
  n: {vector: [0, 0, 1]}
  p: {point: [2.0, 2.2, 0]}
  d: {vector: [-0.8, 0.5, 1.1]}
draw:
  - plane: {span: [[3, 0, 0], [0, 3.4, 0]]}
    at: [-0.4, -0.4, 0]
    opacity: 0.15
  - vector: u
    label: '\vec{u}'
  - vector: v
    label: '\vec{v}'
  - angle: {between: [u, v], radius: 0.6}
    color: red
    label: '\theta'
    value: .1f
  - segment: [p, 'p + d']
    width: 1
  - segment: [p, 'p + d - dot(d, n) * n']
    dashed: true
    width: 0.6
  - angle: {line_plane: [d, n], radius: 0.55}
    at: p
    color: blue
    label: '\varphi'
    value: .1f
  - vector: n
    at: p
    color: grey
    label: '\vec{n}'
  - angle: {between: ['d - dot(d, n) * n', n], radius: 0.3}
    at: p
    color: grey
