# Fig. 7.1: x rotated by theta about the unit vector v into y (eq. 7.12-7.17).
# The orthogonal basis [x_perp, v x x, x_par] of the construction, and the arc
# of theta in the plane perpendicular to v through the tip of x_par.
figure: {width: a4-article, dpi: 300}
camera: {elevation: 30, azimuth: -62, fit: content, fov: 25}
let:
  theta: 70 deg
  rod: {rodrigues: {axis: [0, 0, 1], angle: theta, vector: [1.3, 0.2, 1.6]}}
draw:
  - line: {through: origin, direction: rod.v, extent: [-0.25, 1.75]}
    color: grey
    width: 0.6
  - vector: rod.x
    color: blue
    label: '\vec{x}'
  - vector: rod.y
    color: red
    label: '\vec{y}'
  - vector: rod.x_parallel
    color: green
    label: {text: '\vec{x}_\parallel', placement: left}
  # v over x_par: the unit vector along the axis, drawn on top of the longer x_par
  - vector: rod.v
    color: black
    width: 1.4
    label: {text: '\vec{v}', placement: right}
  - vector: rod.x_perp
    at: rod.x_parallel
    color: blue
    dashed: true
  - label: '\vec{x}_\perp'
    at: rod.x_parallel + 0.75 * rod.x_perp
    color: blue
    placement: below
  - vector: rod.x_cross
    at: rod.x_parallel
    color: purple
    label: '\vec{v}\times\vec{x}'
  - vector: rod.y - rod.x_parallel
    at: rod.x_parallel
    color: red
    dashed: true
  - arc: {center: rod.x_parallel, axis: rod.v, from: rod.x_perp, angle: theta, radius: 0.45 * norm(rod.x_perp)}
    label: {text: '\theta', placement: right}
  - right_angle: {between: [rod.x_perp, rod.x_cross], size: 0.15}
    at: rod.x_parallel
  - right_angle: {between: [-rod.x_parallel, rod.x_perp], size: 0.15}
    at: rod.x_parallel
  - point: origin
    label: {text: 'o', placement: below_left}
