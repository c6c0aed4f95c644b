# A fan of rotations of one vector about an axis (eq. 7.17): x turned by
# k * 30 degrees, k = 0..6, each tip on the circle the Rodrigues formula
# sweeps; the angles printed from the loop variable.
figure: {size: ["10 cm", "8 cm"], dpi: 200, crop: content, margin: 2 mm}
camera: {elevation: 22, azimuth: -55, fit: content, fov: 28}
let:
  v: {vector: 'normalize([0.2, 0.1, 1])'}
  x: {vector: [1.2, 0, 0.5]}
draw:
  - vector: v
    color: green
    label: {text: '\vec{v}', placement: left}
  - curve: {point: 'rotation(v, t) * x', over: {t: [0, 2*pi]}}
    color: gray
    dashed: true
  - for: {k: range(7)}
    draw:
      - vector: 'rotation(v, k * 30 deg) * x'
        color: blue
        width: 0.8
        label: '{= 30*k : d}^\circ'
