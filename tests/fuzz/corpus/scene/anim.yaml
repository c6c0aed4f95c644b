figure: {size: [64, 48], dpi: 50}
animate: {frames: 6, params: {theta: {from: 0, to: 2*pi, easing: in_out}}}
let:
  v: {vector: [cos(30 deg), sin(30 deg), 0]}
  R: {rotation: {axis: v, angle: theta}}
draw:
  - disc: {center: origin, normal: ez, radius: pi}
    opacity: 0.2
  - trail: {point: R.euler_vector}
    jump: 1
  - arc: {axis: ez, from: ex, angle: theta, radius: 1}
    label: '\theta'
