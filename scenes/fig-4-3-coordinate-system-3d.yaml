# Fig. 4.3 (notes § 24): an orthonormal basis b1, b2, b3 and a vector x with
# the rectangular box of its coordinates x, y, z. The coordinates come from
# the core (x_beta, eq. 3.15); the faces of the box are rectangles, so
# |x|^2 = x^2 + y^2 + z^2, Pythagoras in three dimensions.
figure: {width: a4-article, dpi: 300}
camera: {elevation: 22, azimuth: -35, fit: content, fov: 21}
let:
  F: {frame: {origin: [0, 0, 0], basis: [[1, 0, 0], [0, 1, 0], [0, 0, 1]]}}
  x: {point: [1.6, 1.3, 1.1]}
  c: {coordinates: {of: x, in: F}}
  X: {vector: c.x * F.b1}
  Y: {vector: c.y * F.b2}
  Z: {vector: c.z * F.b3}
draw:
  # The box of the coordinates, without the three edges that lie on the
  # basis vectors (they would be drawn over them).
  - polyline: [F.b1, X, X + Y, Y, F.b2]
    dashed: true
    color: grey
    width: 0.6
  - polyline: [F.b3, Z, Z + X, X]
    dashed: true
    color: grey
    width: 0.6
  - polyline: [Z, Z + Y, Y]
    dashed: true
    color: grey
    width: 0.6
  - polyline: [X + Y, x, X + Z]
    dashed: true
    color: grey
    width: 0.6
  - segment: [x, Y + Z]
    dashed: true
    color: grey
    width: 0.6
  - label: 'x'
    at: Y + Z + 0.5 * X
    color: grey
    placement: above_right
  - label: 'y'
    at: X + 0.5 * Y
    color: grey
    placement: below_right
  - label: 'z'
    at: X + Y + 0.5 * Z
    color: grey
    placement: right
  - frame: F
    color: blue
    width: 1.3
    labels: ['\vec{b}_1', {text: '\vec{b}_2', placement: below_right}, '\vec{b}_3']
  - vector: x
    color: red
    width: 1.3
    label: {text: '\vec{x}', placement: above}
