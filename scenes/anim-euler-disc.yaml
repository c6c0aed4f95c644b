# An animation (notes § 7.2, 7.4): a rotation about a fixed axis v in the xy
# plane by theta from 0 to 2 pi, and the trail of its Euler vector on the
# disc of radius pi. At theta = pi the Euler vector reaches the boundary at
# pi v and continues from -pi v: the two points are the same rotation, so the
# trail jumps across the disc.
figure: {size: [1200, 1000], dpi: 200}
camera: {target: [0, 0, 0], elevation: 38, azimuth: -60, distance: 15, fov: 32}
animate: {frames: 48, fps: 24, params: {theta: {from: 0, to: 2*pi}}}
let:
  v: {vector: [cos(30 deg), sin(30 deg), 0]}
  R: {rotation: {axis: v, angle: theta}}
draw:
  - disc: {center: origin, normal: ez, radius: pi}
    color: red
    opacity: 0.15
  - polyline: [[-pi, 0, 0], [pi, 0, 0]]
    color: grey
    width: 0.4
  - polyline: [[0, -pi, 0], [0, pi, 0]]
    color: grey
    width: 0.4
  - segment: [pi * v, -pi * v]
    dashed: true
    color: grey
    width: 0.5
  - trail: {point: R.euler_vector}
    color: blue
    width: 1.4
    jump: 1.0
    label: {text: '\theta\vec{v}', placement: above_right}
  - point: pi * v
    color: red
    hollow: true
  - point: -pi * v
    color: red
    hollow: true
  - label: '\pi\vec{v}'
    at: pi * v
    color: red
    placement: below_right
  - label: '-\pi\vec{v}'
    at: -pi * v
    color: red
    placement: above_left
