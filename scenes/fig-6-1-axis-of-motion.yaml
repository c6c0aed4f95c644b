# Fig. 6.1 (notes § 29): every motion m(x) = R x + o' (eq. 4.7) has an axis of
# motion a, found by the core (§ 29-31). (a) The motion is a screw: a
# rotation about a by the angle theta of R (the body, blue, to its grey
# copy), followed by a translation along a (to the red copy, m of the body).
# (b) A point x on a, y = m(x) and z = m(y) stay on a, with z - y = y - x
# (eq. 6.1).
figure: {width: a4-article, dpi: 300}
let:
  m: {motion: {rotation: {axis: [0, 0, 1], angle: 80 deg}, translation: [1.6, 0.4, 1.2]}}
  a: {axis_of_motion: m}
  # a small triangular body beside the axis, then rotated about a, then moved by m
  k1: {point: 'a.P + [1.2, 0, -0.1]'}
  k2: {point: 'k1 + [0.55, 0, 0]'}
  k3: {point: 'k1 + [0.2, 0, 0.5]'}
  r1: {point: a.P + m.R * (k1 - a.P)}
  r2: {point: a.P + m.R * (k2 - a.P)}
  r3: {point: a.P + m.R * (k3 - a.P)}
  m1: {moved: {point: k1, by: m, as: alibi}}
  m2: {moved: {point: k2, by: m, as: alibi}}
  m3: {moved: {point: k3, by: m, as: alibi}}
  x: {point: a.P - 0.9 * a.direction}
  y: {moved: {point: x, by: m, as: alibi}}
  z: {moved: {point: y, by: m, as: alibi}}
panels:
  - tag: '(a)'
    camera: {elevation: 32, azimuth: -50, fit: content, fov: 25}
    draw:
      - line: {through: a.P, direction: a.direction, extent: [-0.7, 2.1]}
        color: black
        width: 1.0
      - label: 'a'
        at: a.P + 2.05 * a.direction
        placement: right
      - segment: [a.P - 0.1 * a.direction, k1]
        color: grey
        dashed: true
        width: 0.5
      - segment: [a.P - 0.1 * a.direction, r1]
        color: grey
        dashed: true
        width: 0.5
      - arc: {center: a.P - 0.1 * a.direction, axis: a.direction, from: k1 - a.P + 0.1 * a.direction, angle: a.angle, radius: 1.2}
        color: grey
        label: {text: '\theta', placement: right}
      - arrow: {from: r1, to: m1}
        color: grey
        width: 0.8
      - polyline: [k1, k2, k3]
        closed: true
        color: blue
        width: 1.2
      - polyline: [r1, r2, r3]
        closed: true
        color: grey
        dashed: true
        width: 0.9
      - polyline: [m1, m2, m3]
        closed: true
        color: red
        width: 1.2
      - label: 'm'
        at: m3
        color: red
        placement: above_right
  - tag: '(b)'
    width: 0.5  # a line and three points: a narrow panel
    camera: {elevation: 16, azimuth: -25, fit: content, fov: 23}
    draw:
      - segment: [x - 0.45 * a.direction, x]
        color: black
        width: 1.0
      - segment: [z, z + 0.45 * a.direction]
        color: black
        width: 1.0
      - label: 'a'
        at: z + 0.4 * a.direction
        placement: right
      - arrow: {from: x, to: y}
        color: red
        width: 1.3
        label_at: middle
        label: {text: 'm', placement: left}
      - arrow: {from: y, to: z}
        color: red
        width: 1.3
        label_at: middle
        label: {text: 'm', placement: left}
      - point: x
        label: {text: 'x', placement: right}
      - point: y
        label: {text: 'y', placement: right}
      - point: z
        label: {text: 'z', placement: right}
