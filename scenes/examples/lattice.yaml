# Nested loops: the lattice of integer combinations i b1 + j b2 of a basis,
# each point labelled with its coordinates.
figure: {size: ["10 cm", "8 cm"], dpi: 200}
camera: {projection: orthographic, fit: content}
let:
  B: {basis: [[1, 0.25], [0.35, 0.9]]}
draw:
  - for: {i: range(3), j: range(3)}
    draw:
      - point: 'i * B.b1 + j * B.b2'
        label: {text: '({= i}, {= j})', placement: below_right}
  - basis: B
    color: blue
    label_at: middle
    labels: [{text: '\vec{b}_1', placement: above}, {text: '\vec{b}_2', placement: left}]
