# Fig. 3.10 (notes § 3.4): the affine space (P, L, phi). Left, points of P
# and pairs of them, the geometric vectors (x, y); phi assigns to a pair its
# free vector, and # attaches a free vector to a point (y = x # u). Right,
# the free vectors of L drawn bound at a point o: the free sum u [+] v = w of
# Fig. 3.9 realised by the bound sum (o, u) (+) (o, v) (eq. 3.12).
figure: {width: a4-article, dpi: 300}
camera: {projection: orthographic, fit: content}
let:
  x: {point: [-0.45, -0.4]}
  y: {point: [0.25, -0.2]}
  z: {point: [0.05, 0.45]}
  u: {vector: y - x}
  v: {vector: z - y}
  o: {point: [1.75, -0.45]}
  w: {vector: u + v}
draw:
  - disc: {center: [-0.05, 0, -0.01], normal: ez, radius: 0.95}
    color: sand
    opacity: 0.35
  - label: 'P'
    at: [-0.75, 0.75]
    color: grey
    placement: center
  - disc: {center: [2.35, 0, -0.01], normal: ez, radius: 0.95}
    color: lightblue
    opacity: 0.35
  - label: 'L'
    at: [3.2, 0.8]
    color: grey
    placement: center
  - arrow: {from: x, to: y}
    color: blue
    label_at: middle
    label: {text: '\varphi(x,y) = \vec{u}', placement: below_right}
  - arrow: {from: y, to: z}
    color: red
    label_at: middle
    label: {text: '\varphi(y,z) = \vec{v}', placement: right}
  - arrow: {from: x, to: z}
    color: black
    label_at: middle
    label: {text: '\varphi(x,z) = \vec{w}', placement: above_left}
  - point: x
    label: {text: 'x', placement: below_left}
  - point: y
    label: {text: 'y = x \# \vec{u}', placement: right}
  - label: 'z'
    at: z
    placement: above
  - parallelogram: {span: [u, v]}
    at: o
    color: grey
    width: 0.5
  - vector: u
    at: o
    color: blue
    label: {text: '\vec{u}', placement: below_right}
  - vector: v
    at: o
    color: red
    label: {text: '\vec{v}', placement: left}
  - vector: w
    at: o
    color: black
    width: 1.3
    label: {text: '\vec{w} = \vec{u} \boxplus \vec{v}', placement: above}
  - point: o
    label: {text: 'o', placement: below_left}
  - label: '(o, \vec{w}) = (o, \vec{u}) \oplus (o, \vec{v})'
    at: [2.35, -1.1]
    placement: center
