figure: {size: [64, 48], dpi: 50}
let:
  m: {motion: {rotation: {axis: [0, 0, 1], angle: 60 deg}, translation: [1, 0, 0.5]}}
  a: {axis_of_motion: m}
draw:
  - axis_of_motion: a
  - point: m.o_prime
    label: "o'"
