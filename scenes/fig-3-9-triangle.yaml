# Fig. 3.9 (notes § 3.4): three points x, y, z give the free vectors
# u = phi(x, y), v = phi(y, z) and w = phi(x, z). Bound at x, v is
# represented by (x, t), a translate of (y, z); (x, y) + (x, t) = (x, z),
# so u [+] v = w, the triangle identity (axiom A1, eq. 3.12).
figure: {width: a4-article, dpi: 300}
camera: {projection: orthographic, fit: content}
let:
  x: {point: [0, 0]}
  y: {point: [1.55, 0.35]}
  z: {point: [1.25, 1.55]}
  t: {point: x + (z - y)}
draw:
  - segment: [t, z]
    color: grey
    dashed: true
    width: 0.5
  - arrow: {from: x, to: t}
    color: red
    dashed: true
    label_at: middle
    label: {text: '\vec{v}', placement: left}
  - arrow: {from: x, to: y}
    color: blue
    label_at: middle
    label: {text: '\vec{u}', placement: below}
  - arrow: {from: y, to: z}
    color: red
    label_at: middle
    label: {text: '\vec{v}', placement: right}
  - arrow: {from: x, to: z}
    color: black
    width: 1.3
    label_at: middle
    label: {text: '\vec{w}', placement: above_left}
  - point: x
    label: {text: 'x', placement: below_left}
  - label: 'y'
    at: y
    placement: right
  - label: 'z'
    at: z
    placement: above
  - label: 't'
    at: t
    placement: above_left
