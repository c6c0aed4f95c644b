# Fig. 3.2 (notes § 3.1.1): geometric scalars are oriented rulers.
# (a) Addition: ruler b is translated so that it starts at the end of a; the
# two together are the ruler a + b.
# (b) Multiplication: a unit ruler 1 (and -1, with 1 + (-1) = 0) on one line,
# a on a line through 0 at an acute angle, b laid along 1. The parallel to
# (1, a) through the end of b meets the line of a at the end of ab (similar
# triangles), found by the core as the intersection of the two lines.
figure: {width: a4-article, height: 5.3 cm, dpi: 300}
let:
  a_len: 1.25
  b_len: 0.8
  # (a)
  p0: {point: [-1.05, -0.15]}
  a_end: {along: {from: p0, toward: p0 + ex, distance: a_len}}
  sum_end: {along: {from: a_end, toward: a_end + ex, distance: b_len}}
  b_home: {point: [-0.55, 0.55]}
  lift: {vector: [0, 0.2]}
  # (b)
  f: {vector: [cos(38 deg), sin(38 deg)]}
  one: {point: ex}
  minus_one: {point: -1 * ex}
  a: {point: 1.1 * f}
  b: {point: 1.55 * ex}
  ab: {intersection: [{through: b, direction: a - one}, {through: origin, direction: f}]}
  below: {vector: [0, -0.16]}
  side: {vector: '0.16 * [-f.y, f.x]'}
panels:
  - tag: '(a)'
    camera: {projection: orthographic, fit: content}
    draw:
      - ruler: {from: b_home, to: b_home + b_len * ex}
        color: grey
      - label: 'b'
        at: b_home + 0.5 * b_len * ex
        color: grey
        placement: above
      - arrow: {from: b_home + b_len * ex, to: sum_end + lift}
        color: grey
        dashed: true
        width: 0.5
      - ruler: {from: p0 + lift, to: a_end + lift}
        color: brown
      - label: 'a'
        at: p0 + lift + 0.5 * a_len * ex
        color: brown
        placement: above
      - ruler: {from: a_end + lift, to: sum_end + lift}
        color: brown
      - label: 'b'
        at: a_end + lift + 0.5 * b_len * ex
        color: brown
        placement: above
      - ruler: {from: p0 - lift, to: sum_end - lift}
        color: blue
      - label: 'a+b'
        at: p0 - lift + 0.5 * (a_len + b_len) * ex
        color: blue
        placement: below
      - segment: [p0 + 1.45 * lift, p0 - 1.45 * lift]
        color: grey
        width: 0.5
      - segment: [sum_end + 1.45 * lift, sum_end - 1.45 * lift]
        color: grey
        width: 0.5
  - tag: '(b)'
    camera: {projection: orthographic, fit: content}
    draw:
      - line: {through: origin, direction: ex, extent: [-1.3, 2.0]}
        color: grey
        width: 0.5
      - line: {through: origin, direction: f, extent: [-0.15, 1.95]}
        color: grey
        width: 0.5
      - segment: [one, a]
        color: black
        dashed: true
        width: 0.6
      - segment: [b, ab]
        color: black
        dashed: true
        width: 0.6
      - ruler: {from: origin, to: minus_one}
        color: grey
      - ruler: {from: origin, to: one}
        color: brown
      - ruler: {from: below, to: b + below}
        color: green
      - ruler: {from: origin, to: a}
        color: brown
      - ruler: {from: side, to: ab + side}
        color: blue
      - point: origin
        label: {text: '0', placement: above_left}
      - point: one
        label: {text: '1', placement: above}
      - point: minus_one
        label: {text: '-1', placement: above}
      - point: b
      - label: 'b'
        at: b + below
        color: green
        placement: below
      - point: a
        label: {text: 'a', placement: right}
      - point: ab
        label: {text: 'ab', placement: right}
