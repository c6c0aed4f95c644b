# A chain of equal links, Denavit-Hartenberg style: each link turns by theta
# about its z axis and rises d, then turns by alpha about the new x axis and
# reaches a along it, L = Rot_z(theta) Trans_z(d) Rot_x(alpha) Trans_x(a).
# Frame k is L^k: the motions compose (n * m is n after m).
figure: {size: ["12 cm", "9 cm"], dpi: 200, crop: content, margin: 2 mm}
camera: {elevation: 38, azimuth: -80, fit: content, fov: 28}
params: {theta: 50 deg, alpha: 20 deg, a: 1.2, d: 0.25}
let:
  L: {motion: 'motion(rotation(ez, theta), [0, 0, d]) * motion(rotation(ex, alpha), [a, 0, 0])'}
  F: {frame: {origin: [0, 0, 0], basis: [[1, 0, 0], [0, 1, 0], [0, 0, 1]]}}
draw:
  - for: {k: range(5)}
    draw:
      - frame: F
        motion: L^k
        scale: 0.45
        color: blue
  # each label on the side of its origin that the links and axes leave free
  - for: {k: range(3)}
    draw:
      - label: {text: 'F_{= k}', placement: below_right}
        at: 'L^k * origin'
        color: blue
  - for: {k: [3, 4]}
    draw:
      - label: {text: 'F_{= k}', placement: right}
        at: 'L^k * origin'
        color: blue
  - for: {k: range(4)}
    draw:
      - segment: ['L^k * origin', 'L^(k + 1) * origin']
        width: 2.4
        color: gray
