# Directions of travel marked inside paths: heads halfway along each side of
# a closed triangle (the loop a -> b -> c -> a), along a helix at each
# quarter, and inside an arc and a segment.
figure: {size: ["11 cm", "7 cm"], dpi: 200, crop: content, margin: 2 mm}
camera: {elevation: 35, azimuth: -70, fit: content, fov: 28}
let:
  a: {point: [0, 0, 0]}
  b: {point: [1.6, 0, 0]}
  c: {point: [0.5, 1.3, 0]}
draw:
  - polyline: [a, b, c]
    closed: true
    heads: [0.18, 0.53, 0.86]
  - point: a
    label: a
  - point: b
    label: b
  - point: c
    label: c
  - curve: {point: '[2.6 + 0.5 * cos(t), 0.5 + 0.5 * sin(t), 0.08 * t]', over: {t: [0, 4 * pi]}, samples: 400}
    color: blue
    heads: [0.25, 0.5, 0.75, 1]
  - arc: {center: [0.75, 0.45, 0], axis: ez, from: ex, angle: 270 deg, radius: 0.22}
    color: red
    arrow: false
    heads: [0.5]
  - segment: [[0, -0.5, 0], [3.1, -0.5, 0]]
    color: grey
    heads: [0.5]
