# Fig. 3.8 (notes § 3.3): the free vector A(o,x) is added to A(p,y) by
# translating (o,x) to (q,x') and (p,y) to (q,y'), adding the bound vectors
# (q,z) = (q,x') + (q,y') (the parallelogram of their sum), and taking
# A(o,x) [+] A(p,y) = A(q,z).
figure: {width: a4-article, dpi: 300}
camera: {projection: orthographic, fit: content}
let:
  o: {point: [-0.1, 1.55]}
  x: {point: [0.75, 1.85]}
  p: {point: [0.0, 0.1]}
  y: {point: [0.3, 0.75]}
  q: {point: [1.45, 0.15]}
  xp: {point: q + (x - o)}
  yp: {point: q + (y - p)}
  z: {point: q + (x - o) + (y - p)}
draw:
  - arrow: {from: o, to: q}
    color: grey
    dashed: true
    width: 0.5
  - arrow: {from: p, to: q}
    color: grey
    dashed: true
    width: 0.5
  - parallelogram: {span: [x - o, y - p]}
    at: q
    color: grey
    width: 0.6
  - arrow: {from: o, to: x}
    color: blue
  - arrow: {from: p, to: y}
    color: red
  - arrow: {from: q, to: xp}
    color: blue
  - arrow: {from: q, to: yp}
    color: red
  - arrow: {from: q, to: z}
    color: black
    width: 1.3
  - point: o
    label: {text: 'o', placement: left}
  - label: 'x'
    at: x
    placement: above
  - point: p
    label: {text: 'p', placement: below}
  - label: 'y'
    at: y
    placement: above_left
  - point: q
    label: {text: 'q', placement: below}
  - label: "x'"
    at: xp
    color: blue
    placement: below_right
  - label: "y'"
    at: yp
    color: red
    placement: left
  - label: 'z'
    at: z
    placement: above_right
