# A figure of a lecturer's own course: a basis and a vector in it.
figure: {size: ["6 cm", "4.5 cm"], dpi: 150}
camera: {target: [0.2, 0.35, 0.45], elevation: 20, azimuth: 130, distance: 5, fov: 28}
let:
  b: {basis: [[1, 0, 0], [0.4, 1, 0], [0, 0.3, 1]]}
draw:
  - basis: b
    color: blue
    labels: ['\vec{b}_1', '\vec{b}_2', '\vec{b}_3']
  - point: origin
