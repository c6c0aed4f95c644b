# Fig. 3.7 (notes § 3.3): (a) the set A of all geometric vectors: points and
# arrows between pairs of them. (b) A is partitioned into free vectors, the
# classes of arrows related by a translation: two free vectors A(o,x) and
# A(o,y), each drawn as several equal parallel arrows in its own colour.
figure: {width: a4-article, height: 5.55 cm, dpi: 300}
let:
  o: {point: [-0.9, -0.55]}
  x: {point: [-0.15, -0.2]}
  y: {point: [-0.65, 0.35]}
panels:
  - tag: '(a)'
    camera: {projection: orthographic, fit: {content, share: figure}}
    draw:
      - arrow: {from: [-0.9, -0.6], to: [-0.2, -0.25]}
      - arrow: {from: [-0.2, -0.25], to: [0.35, 0.55]}
      - arrow: {from: [0.7, -0.55], to: [-0.2, -0.25]}
      - arrow: {from: [-0.75, 0.6], to: [0.35, 0.55]}
      - arrow: {from: [0.7, -0.55], to: [0.95, 0.25]}
      - arrow: {from: [-0.9, -0.6], to: [-0.75, 0.6]}
      - {point: [-0.9, -0.6], radius: 1.4}
      - {point: [-0.2, -0.25], radius: 1.4}
      - {point: [0.35, 0.55], radius: 1.4}
      - {point: [0.7, -0.55], radius: 1.4}
      - {point: [-0.75, 0.6], radius: 1.4}
      - {point: [0.95, 0.25], radius: 1.4}
      - {point: [0.2, -0.75], radius: 1.4}
  - tag: '(b)'
    camera: {projection: orthographic, fit: {content, share: figure}}
    draw:
      - free_vector: x - o
        anchors: [o, [-0.55, 0.45], [0.2, -0.8]]
        color: blue
        label: {text: 'A_{(o,x)}', placement: below_right}
      - free_vector: y - o
        anchors: [o, [-0.05, -0.78], [0.55, -0.25]]
        color: red
        label: {text: 'A_{(o,y)}', placement: left}
      - point: o
        label: {text: 'o', placement: below_left}
