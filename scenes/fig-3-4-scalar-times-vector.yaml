# Fig. 3.4 (notes § 3.1.3): a bound vector x = (o, x) times a geometric
# scalar a. The ruler b reaches from o to x; the product ab of the scalars
# (Fig. 3.2(b)) is laid along the line of x from o, and its end is the point
# y of y = a (.) x.
figure: {width: a4-article, dpi: 300}
camera: {projection: orthographic, fit: content}
let:
  a_len: 1.6
  o: {point: [0, 0]}
  x: {point: [1.05, 0.5]}
  b_len: norm(x - o)
  y: {along: {from: o, toward: x, distance: a_len * b_len}}
  side: {vector: '0.13 * normalize([-(x - o).y, (x - o).x])'}
  a_home: {point: [-0.15, 1.05]}
draw:
  - line: {through: o, direction: x - o, extent: [-0.12, 1.85]}
    color: grey
    width: 0.5
  - ruler: {from: a_home, to: a_home + a_len * ex}
    color: grey
  - label: 'a'
    at: a_home + 0.5 * a_len * ex
    color: grey
    placement: above
  - ruler: {from: o + side, to: x + side}
    color: brown
  - label: 'b'
    at: o + 0.5 * (x - o) + side
    color: brown
    placement: above_left
  - ruler: {from: o - side, to: y - side}
    color: green
  - label: 'ab'
    at: o + 0.5 * (y - o) - side
    color: green
    placement: below_right
  - arrow: {from: o, to: y}
    color: red
    width: 1.0
  - arrow: {from: o, to: x}
    color: blue
    width: 1.6
  - point: o
    label: {text: 'o', placement: below_left}
  - label: 'x'
    at: x
    placement: above_left
  - label: 'y'
    at: y
    placement: above_left
