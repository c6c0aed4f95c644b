# Fig. 3.12 (notes § 3.6): the solutions of [[1, 1], [-1, -1]] x = [2, -2]
# (eq. 3.20) form the line p, an affine space. The core finds a particular
# solution o = [2, 0] and the solutions of the homogeneous system (eq. 3.22),
# the line V through the origin parallel to p (eq. 3.21). With o as origin
# and u = x - o as basis of V, the point x has coordinate 1.
figure: {width: a4-article, dpi: 300}
camera: {projection: orthographic, fit: content}
let:
  s: {solution_space: {matrix: [[1, 1], [-1, -1]], rhs: [2, -2]}}
  o: {point: s.particular}
  u: {vector: s.direction}
  x: {point: o + 1 * u}
draw:
  - vector: [3.2, 0]
    at: [-0.9, 0]
    color: grey
    width: 0.5
    label: {text: 'x_1', placement: below}
  - vector: [0, 3.0]
    at: [0, -0.6]
    color: grey
    width: 0.5
    label: {text: 'x_2', placement: left}
  - line: {through: origin, direction: u, extent: [-0.55, 1.25]}
    color: green
    width: 0.9
  - label: 'V'
    at: -0.5 * u
    color: green
    placement: above_right
  - line: {through: o, direction: u, extent: [-0.5, 2.4]}
    color: blue
    width: 1.1
  - label: 'p'
    at: o - 0.45 * u
    color: blue
    placement: above_right
  - vector: o
    color: black
    label_at: middle
    label: {text: '\vec{o}', placement: below}
  - vector: x
    color: red
    label_at: middle
    label: {text: '\vec{x}', placement: above_left}
  - vector: u
    at: o
    color: green
    width: 1.4
    label_at: middle
    label: {text: '\vec{u}', placement: above_right}
  - point: o
  - point: x
