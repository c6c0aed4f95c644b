# The plane through three points a, b, c and its normal n = (b - a) x (c - a),
# drawn at the centroid, with the normal's coordinates printed.
figure: {size: ["10 cm", "8 cm"], dpi: 200, crop: content, margin: 2 mm}
camera: {elevation: 12, azimuth: -25, fit: content, fov: 28}
let:
  a: {point: [1.5, 0, 0.2]}
  b: {point: [0, 1.4, 0.5]}
  c: {point: [0.3, 0.2, 1.5]}
  n: {vector: 'normalize(cross(b - a, c - a))'}
  g: {point: '(a + b + c) / 3'}
draw:
  - plane: {span: [b - a, c - a]}
    at: a
    opacity: 0.3
  - polyline: [a, b, c]
    closed: true
    width: 0.6
  - point: a
    label: a
  - point: b
    label: b
  - point: c
    label: c
  - vector: n
    at: g
    color: red
    label: {text: '\vec{n} = {= n : .2f}', placement: right}
