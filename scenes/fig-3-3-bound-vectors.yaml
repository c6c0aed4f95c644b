# Fig. 3.3 (notes § 3.1.3): bound vectors are pairs of points (o, x), arrows.
# x is added to y by parallel transport with a ruler: (b) align a ruler with
# x, (c) translate it to begin at y (its end is the point z, where the
# ruler's mark falls, computed by the core), (d) x (+) y = (o, z). The lower
# row adds y to x the same way (e-h) and reaches the same z: addition of
# bound vectors is commutative.
figure: {width: a4-article, height: 6.6 cm, dpi: 300, columns: 4}
let:
  x: {point: [0.95, 0.2]}
  y: {point: [0.3, 0.85]}
  # the end of the ruler x laid from y, and of the ruler y laid from x
  z: {along: {from: y, toward: y + x, distance: norm(x)}}
  z_yx: {along: {from: x, toward: x + y, distance: norm(y)}}
panels:
  - tag: '(a)'
    camera: &cam {projection: orthographic, target: [0.64, 0.52], height: 1.9}
    draw:
      - vector: x
        color: blue
        label: {text: '\vec{x}', placement: below_right}
      - vector: y
        color: red
        label: {text: '\vec{y}', placement: above_left}
      - point: origin
        label: {text: 'o', placement: below_left}
  - tag: '(b)'
    camera: *cam
    draw:
      - vector: x
        color: blue
        label: {text: '\vec{x}', placement: below_right}
      - vector: y
        color: red
        label: {text: '\vec{y}', placement: above_left}
      - point: origin
        label: {text: 'o', placement: below_left}
      - ruler: {from: origin, to: x}
        color: brown
  - tag: '(c)'
    camera: *cam
    draw:
      - vector: x
        color: blue
        label: {text: '\vec{x}', placement: below_right}
      - vector: y
        color: red
        label: {text: '\vec{y}', placement: above_left}
      - point: origin
        label: {text: 'o', placement: below_left}
      - ruler: {from: origin, to: x}
        color: grey
      - arrow: {from: x, to: z}
        color: grey
        dashed: true
        width: 0.5
      - ruler: {from: y, to: z}
        color: brown
      - point: z
        label: {text: 'z', placement: above_right}
  - tag: '(d)'
    camera: *cam
    draw:
      - vector: x
        color: blue
        label: {text: '\vec{x}', placement: below_right}
      - vector: y
        color: red
        label: {text: '\vec{y}', placement: above_left}
      - point: origin
        label: {text: 'o', placement: below_left}
      - segment: [x, z]
        color: grey
        dashed: true
        width: 0.5
      - vector: z
        color: black
        width: 1.3
        label_at: 0.8
        label: {text: '\vec{x}\oplus\vec{y}', placement: above_left}
      - label: 'z'
        at: z
        placement: right
  - tag: '(e)'
    camera: *cam
    draw:
      - vector: x
        color: blue
        label: {text: '\vec{x}', placement: below_right}
      - vector: y
        color: red
        label: {text: '\vec{y}', placement: above_left}
      - point: origin
        label: {text: 'o', placement: below_left}
  - tag: '(f)'
    camera: *cam
    draw:
      - vector: x
        color: blue
        label: {text: '\vec{x}', placement: below_right}
      - vector: y
        color: red
        label: {text: '\vec{y}', placement: above_left}
      - point: origin
        label: {text: 'o', placement: below_left}
      - ruler: {from: origin, to: y}
        color: brown
  - tag: '(g)'
    camera: *cam
    draw:
      - vector: x
        color: blue
        label: {text: '\vec{x}', placement: below_right}
      - vector: y
        color: red
        label: {text: '\vec{y}', placement: above_left}
      - point: origin
        label: {text: 'o', placement: below_left}
      - ruler: {from: origin, to: y}
        color: grey
      - arrow: {from: y, to: z_yx}
        color: grey
        dashed: true
        width: 0.5
      - ruler: {from: x, to: z_yx}
        color: brown
      - point: z_yx
        label: {text: 'z', placement: above_right}
  - tag: '(h)'
    camera: *cam
    draw:
      - vector: x
        color: blue
        label: {text: '\vec{x}', placement: below_right}
      - vector: y
        color: red
        label: {text: '\vec{y}', placement: above_left}
      - point: origin
        label: {text: 'o', placement: below_left}
      - segment: [y, z_yx]
        color: grey
        dashed: true
        width: 0.5
      - vector: z_yx
        color: black
        width: 1.3
        label_at: middle
        label: {text: '\vec{y}\oplus\vec{x}', placement: below_right}
      - label: 'z'
        at: z_yx
        placement: right
