# Fig. 4.2 (notes § 23): (a) a right-angled set-square with equal arms at O,
# along the orthonormal basis b1, b2. (b) The set-square rotated about O: the
# rotated basis b1', b2' and the rectangle through the tip of b1' along b1
# and b2 that measures its coordinates a11, a21, the first column of the
# rotation matrix (eq. 4.10); b2' gives the second column the same way.
figure: {width: a4-article, height: 5.3 cm, dpi: 300}
let:
  R: {rotation: {axis: [0, 0, 1], angle: 35 deg}}
  F: {frame: {origin: [0, 0], basis: [[1, 0], [0, 1]]}}
  b1p: {vector: R.matrix * F.b1}
  b2p: {vector: R.matrix * F.b2}
  a1: {coordinates: {of: b1p, in: F}}
  a2: {coordinates: {of: b2p, in: F}}
panels:
  - tag: '(a)'
    camera: {projection: orthographic, fit: {content, share: figure}}
    draw:
      - polyline: [origin, 0.62 * F.b1, 0.62 * F.b2]
        closed: true
        color: brown
        width: 0.9
      - frame: F
        color: blue
        labels: ['\vec{b}_1', '\vec{b}_2']
        origin_label: {text: 'O', placement: below_left}
      - right_angle: {between: [F.b1, F.b2], size: 0.1}
  - tag: '(b)'
    camera: {projection: orthographic, fit: {content, share: figure}}
    draw:
      - polyline: [origin, 0.62 * b1p, 0.62 * b2p]
        closed: true
        color: brown
        width: 0.9
      # The rectangles' sides along the positive b1 and b2 lie under the
      # axes (and on each other), so only the sides that show are drawn.
      - polyline: [a1.x * F.b1, b1p, a1.y * F.b2]
        color: grey
        dashed: true
        width: 0.6
      - polyline: [origin, a2.x * F.b1, b2p, a2.y * F.b2]
        color: grey
        dashed: true
        width: 0.6
      - label: 'a_{11}'
        at: 0.5 * a1.x * F.b1
        color: grey
        placement: below
      - label: 'a_{21}'
        at: a1.x * F.b1 + 0.5 * a1.y * F.b2
        color: grey
        placement: right
      - frame: F
        color: blue
        labels: ['\vec{b}_1', '\vec{b}_2']
        origin_label: {text: 'O', placement: below_left}
      - right_angle: {between: [b1p, b2p], size: 0.1}
        color: red
      - vector: b1p
        color: red
        label: {text: "\\vec{b}'_1", placement: above_right}
      - vector: b2p
        color: red
        label: {text: "\\vec{b}'_2", placement: above_left}
