figure: {size: [64, 48], dpi: 50}
camera: {target: [0.5, 0.5, 0], elevation: 20, azimuth: -50, distance: 7}
let:
  b: {basis: [[1, 0, 0], [1, 1, 0], [0, 1, 1]]}
  d: {dual_of: b}
draw:
  - plane: {span: [b.b1, b.b2]}
    opacity: 0.3
  - basis: b
    labels: ['\vec{b}_1', '\vec{b}_2', '\vec{b}_3']
  - basis: d
    color: red
  - right_angle: {between: [d.b3, b.b1]}
    at: origin
