# Fig. 3.1 (notes § 3.1): (a) the space around us consists of points; (b) a
# marked ruler aligned with two points u, v: its mark gives the point z on
# the line uv; (c) the same ruler translated elsewhere. Rulers transfer
# distances, they do not measure them.
figure: {width: a4-article, height: 4.75 cm, dpi: 300}
let:
  u: {point: [-1.2, -0.6]}
  v: {point: [0.4, 0.5]}
  z: {along: {from: u, toward: v, distance: 2.2}}
  shift: {vector: [0.6, -0.5]}
panels:
  - tag: '(a)'
    camera: {projection: orthographic, target: [0, 0], height: 3.2}
    draw:
      - {point: [-1.1, 0.9]}
      - {point: [-0.3, 1.2]}
      - {point: [0.8, 0.7]}
      - {point: [-1.2, -0.2]}
      - {point: [0.1, 0.1]}
      - {point: [1.2, -0.3]}
      - {point: [-0.6, -0.9]}
      - {point: [0.6, -1.1]}
      - point: [1.1, 1.3]
        label: {text: 'x', placement: right}
      - point: [-1.1, -1.3]
        label: {text: 'y', placement: right}
  - tag: '(b)'
    camera: {projection: orthographic, target: [0, 0.1], height: 3.6}
    draw:
      - line: {through: u, direction: v - u, extent: [-0.2, 1.45]}
        dashed: true
        color: grey
        width: 0.5
      - ruler: {from: u, to: z}
        color: brown
      - point: u
        label: {text: 'u', placement: below_right}
      - point: v
        label: {text: 'v', placement: below_right}
      - point: z
        label: {text: 'z', placement: below_right}
  - tag: '(c)'
    camera: {projection: orthographic, target: [0, 0.1], height: 3.6}
    draw:
      - ruler: {from: u, to: z}
        color: grey
      - ruler: {from: u + shift, to: z + shift}
        color: brown
      - arrow: {from: u, to: u + shift}
        dashed: true
        color: grey
        width: 0.6
